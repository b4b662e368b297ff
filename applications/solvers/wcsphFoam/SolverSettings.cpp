#include "SolverSettings.hpp"

#include "generation/BasinInput.hpp"

#include "core/Args.hpp"
#include "core/Limits.hpp"
#include "io/dictionary/DictionaryChecks.hpp"

#include <omp.h>

#include <algorithm>
#include <iostream>
#include <sstream>

#include <cmath>
#include <limits>

namespace wcsph::solver {

namespace {

/// sphSchemes shifting { type none | sun2017; coefficient 0.2; antiClumping 0.2;
/// nearSurface 0.9; surfaceBand 1.5; freeSurface 0.6; maxShift 0.1; correctDensity yes;
/// maxVolumeChange 0.01; allowTension no; }
/// (sph/physics/ShiftingPair.hpp).
sph::ShiftingParams readShifting(const io::Dictionary& d) {
    d.checkKeys({"type", "coefficient", "antiClumping", "nearSurface", "surfaceBand",
                 "freeSurface", "maxShift", "correctDensity", "maxVolumeChange",
                 "allowTension", "wallBand"});
    sph::ShiftingParams s;
    // Off unless asked for: with it the full jump's tailwater rises 4 % above Belanger's
    // depth and the toe walks upstream (doc/validation.md, "Strong jets"), so the paper's
    // scheme stays the default and strong jets turn it on.
    s.active = io::getEnumOrDefault<bool>(d, "type", {{"none", false}, {"sun2017", true}}, false);
    s.coefficient = io::getInRangeOrDefault(d, "coefficient", 0.0, 2.0, s.coefficient);
    s.antiClumping = io::getInRangeOrDefault(d, "antiClumping", 0.0, 1.0, s.antiClumping);
    s.freeSurface = io::getInRangeOrDefault(d, "freeSurface", 0.0, 1.0, s.freeSurface);
    s.nearSurface = io::getInRangeOrDefault(d, "nearSurface", s.freeSurface, 1.0, s.nearSurface);
    s.surfaceBand = io::getInRangeOrDefault(d, "surfaceBand", 0.0, 3.0, s.surfaceBand);
    s.maxShift = io::getInRangeOrDefault(d, "maxShift", 0.0, 0.5, s.maxShift);
    s.correctDensity = d.getOrDefault<bool>("correctDensity", s.correctDensity);
    s.allowTension = d.getOrDefault<bool>("allowTension", s.allowTension);
    s.maxVolumeChange =
        io::getInRangeOrDefault(d, "maxVolumeChange", 0.0, 1.0, s.maxVolumeChange);
    // Within the support (4 dx): the scan looks at the cell rows of the support only.
    s.wallBand = io::getInRangeOrDefault(d, "wallBand", 0.0, 4.0, s.wallBand);
    return s;
}

/// sphSchemes densityRelaxation { time 0.05; period 0.001; edgeFull 0.005; edgeNone 0.03; }
/// (solvers/wcsph/SchemeParams.hpp, DensityRelaxation); without it, or with time 0: off.
solvers::DensityRelaxation readRelaxation(const io::Dictionary& d) {
    d.checkKeys({"time", "period", "edgeFull", "edgeNone"});
    solvers::DensityRelaxation r;
    // At least a millisecond (three acoustic times h / c0 at h1/5; shorter would jump the
    // density in a few pressure waves), at most a minute; 0 (the default) is off.
    r.time = io::getInRangeOrDefault(d, "time", 0.0, 60.0, r.time);
    if (r.time > 0 && r.time < 1e-3) {
        throw d.error("time", io::showValue(r.time) + " s is below 0.001 s: the density would "
                                                      "jump to the summation density within a "
                                                      "few acoustic times (0 turns it off)");
    }
    r.period = io::getInRangeOrDefault(d, "period", 0.0, r.time, r.period);
    r.edgeFull = io::getInRangeOrDefault(d, "edgeFull", 0.0, 0.5, r.edgeFull);
    r.edgeNone = io::getInRangeOrDefault(d, "edgeNone", r.edgeFull, 1.0, r.edgeNone);
    if (!(r.edgeNone > r.edgeFull)) {
        throw d.error("edgeNone", "must be above edgeFull (" + io::showValue(r.edgeFull) + ")");
    }
    return r;
}

using io::getEnumOrDefault;
using io::getInRangeOrDefault;
using io::getPositive;
using io::showValue;

double finite(const io::Dictionary& d, const std::string& key) {
    const double v = d.get<double>(key);
    if (!std::isfinite(v)) {
        throw d.error(key, "must be a finite number, found " + showValue(v));
    }
    return v;
}

/// v in [lo, hi] with the unit in the message: "1e+300 kg/m3 is outside the range 1 .. 1e+05".
double inRange(const io::Dictionary& d, const std::string& key, double v, double lo, double hi,
               const std::string& unit) {
    if (!(v >= lo && v <= hi)) {
        throw d.error(key, showValue(v) + unit + " is outside the range " + showValue(lo) +
                               " .. " + showValue(hi) + unit);
    }
    return v;
}

boundaries::BufferZone readZone(const io::Dictionary& pp, const std::string& name) {
    boundaries::BufferZone z;
    if (!pp.isDict(name)) {
        return z;
    }
    const io::Dictionary& d = pp.subDict(name);
    z.active = true;
    z.xStart = finite(d, "xStart");
    z.xEnd = finite(d, "xEnd");
    z.depth = getPositive<double>(d, "depth");
    z.velocity = finite(d, "velocity");
    if (std::abs(z.velocity) > limits::maxVelocity) {
        throw d.error("velocity", showValue(z.velocity) + " m/s is outside the range -" +
                                      showValue(limits::maxVelocity) + " .. " +
                                      showValue(limits::maxVelocity) + " m/s");
    }
    z.layers = getInRangeOrDefault(d, "layers", limits::minLayers, limits::maxLayers, 4);
    z.bedY = d.found("bedY") ? finite(d, "bedY") : 0.0;
    if (!(z.xEnd > z.xStart)) {
        throw d.error("xEnd", "must be greater than xStart");
    }
    return z;
}

} // namespace

Settings readSettings(const std::filesystem::path& caseDir, const io::Dictionary& controlDict) {
    Settings s;
    const auto physical = io::Dictionary::read(caseFile(caseDir, "constant/physicalProperties"));
    physical.checkKeys({"rho0", "g", "nu", "FoamFile"});
    const auto particles = io::Dictionary::read(caseFile(caseDir, "constant/particleProperties"));
    const auto schemes = io::Dictionary::read(caseFile(caseDir, "system/sphSchemes"));
    schemes.checkKeys({"kernel", "hByDx", "cfl", "viscosity", "densityDiffusion", "walls",
                       "densityBand", "skin", "writeVTK", "wallCheckInterval",
                       "fieldPrecision", "pairPrecision", "pairLoop", "shifting", "densityRelaxation"});

    solvers::SchemeParams& p = s.scheme;
    p.kernel = getEnumOrDefault<kernels::KernelType>(
        schemes, "kernel",
        {{kernels::RenormalisedGaussian::name, kernels::KernelType::renormalisedGaussian},
         {kernels::WendlandC2::name, kernels::KernelType::wendlandC2}},
        kernels::KernelType::renormalisedGaussian);
    p.dx = getPositive<double>(particles, "dx");
    const double defaultHByDx =
        p.kernel == kernels::KernelType::wendlandC2 ? 2.0 : 4.0 / 3.0;
    p.h = getInRangeOrDefault(schemes, "hByDx", 0.5, 4.0, defaultHByDx) * p.dx;
    p.eos.rho0 = inRange(physical, "rho0", getPositive<double>(physical, "rho0"),
                         limits::minRho0, limits::maxRho0, " kg/m3");
    if (particles.found("rho0")) {
        const double made = getPositive<double>(particles, "rho0");
        if (std::abs(made - p.eos.rho0) > 1e-9 * made) {
            throw physical.error("rho0", "rho0 " + showValue(p.eos.rho0) +
                                             " kg/m3 differs from the rho0 " + showValue(made) +
                                             " kg/m3 the particles were generated with "
                                             "(constant/particleProperties); rerun "
                                             "jumpGenerate -overwrite");
        }
    }
    p.g = physical.get<Vector2>("g");
    if (!(p.g.y() < 0) || !p.g.allFinite()) {
        throw physical.error("g", "gravity must point down the y axis (bed at y = 0), e.g. "
                                  "(0 -9.81), found (" + showValue(p.g.x()) + " " +
                                  showValue(p.g.y()) + ")");
    }
    {
        const double gNorm = std::hypot(p.g.x(), p.g.y());
        if (!(gNorm >= limits::minGravity && gNorm <= limits::maxGravity)) {
            throw physical.error("g", "|g| = " + showValue(gNorm) +
                                          " m/s2 is outside the range " +
                                          showValue(limits::minGravity) + " .. " +
                                          showValue(limits::maxGravity) + " m/s2");
        }
    }
    if (physical.found("nu")) {
        const double nu = physical.get<double>("nu");
        if (!(nu >= 0)) {
            throw physical.error("nu", "must not be negative, found " + showValue(nu));
        }
        inRange(physical, "nu", nu, 0.0, limits::maxNu, " m2/s");
    }
    p.eos.c0 = getPositive<double>(particles, "c0");
    {
        // A c0 far too small is a (diagnosed) divergence, not an input error; a c0 below
        // limits::minC0 cannot be a sound speed at all.
        inRange(particles, "c0", p.eos.c0, limits::minC0, limits::maxC0, " m/s");
    }

    const io::Dictionary visc = schemes.subDictOrEmpty("viscosity");
    visc.checkKeys({"alpha"});
    p.alpha = getInRangeOrDefault(visc, "alpha", 0.0, limits::maxAlpha, 0.02);
    const io::Dictionary diff = schemes.subDictOrEmpty("densityDiffusion");
    diff.checkKeys({"type", "delta"});
    p.diffusion = getEnumOrDefault<sph::DensityDiffusion>(
        diff, "type",
        {{"none", sph::DensityDiffusion::none},
         {"molteniColagrossi", sph::DensityDiffusion::molteniColagrossi},
         {"fourtakas", sph::DensityDiffusion::fourtakas}},
        sph::DensityDiffusion::fourtakas);
    p.delta = getInRangeOrDefault(diff, "delta", 0.0, 1.0, 0.1);
    const io::Dictionary walls = schemes.subDictOrEmpty("walls");
    walls.checkKeys({"slip", "separation"});
    p.slip = getEnumOrDefault<boundaries::WallSlip>(
        walls, "slip",
        {{"free", boundaries::WallSlip::freeSlip}, {"no", boundaries::WallSlip::noSlip}},
        boundaries::WallSlip::freeSlip);
    p.wallSeparation = walls.getOrDefault<bool>("separation", false);
    p.shifting = readShifting(schemes.subDictOrEmpty("shifting"));
    p.relaxation = readRelaxation(schemes.subDictOrEmpty("densityRelaxation"));

    // CFL: controlDict maxCo or sphSchemes cfl (both given and different is an error).
    double cfl = 0.2;
    const bool inSchemes = schemes.found("cfl");
    const bool inControl = controlDict.found("maxCo");
    if (inSchemes) {
        cfl = schemes.get<double>("cfl");
    }
    if (inControl) {
        const double c = controlDict.get<double>("maxCo");
        if (inSchemes && c != cfl) {
            throw controlDict.error("maxCo", "differs from 'cfl' in system/sphSchemes (" +
                                                 showValue(cfl) + "); give only one");
        }
        cfl = c;
    }
    if (!(cfl >= 0.01 && cfl <= 1)) {
        const std::string why = "CFL number must be in 0.01 .. 1, found " + showValue(cfl) +
                                (cfl > 1 ? " (CFL above 1 is unstable)" : "");
        throw(inControl ? controlDict.error("maxCo", why) : schemes.error("cfl", why));
    }
    p.cfl = cfl;
    p.densityBand = io::getPositiveOrDefault(schemes, "densityBand", p.densityBand);
    if (p.densityBand > limits::maxDensityBand) {
        throw schemes.error("densityBand", "must be in (0, " +
                                               showValue(limits::maxDensityBand) +
                                               "], found " + showValue(p.densityBand) +
                                               " (a band that wide switches the density "
                                               "divergence check off)");
    }
    p.skin = getInRangeOrDefault(schemes, "skin", 0.0, 1.0, 0.1); // a fraction of h
    p.wallCheckInterval = schemes.getOrDefault<int>("wallCheckInterval", 50);
    if (p.wallCheckInterval < 0) {
        throw schemes.error("wallCheckInterval", "must be >= 0 (0: off), found " +
                                                     std::to_string(p.wallCheckInterval));
    }
    // Storage precision of velocity, rho and p (positions are always double).
    p.singleFields = getEnumOrDefault<bool>(schemes, "fieldPrecision",
                                            {{"double", false}, {"single", true}}, false);
    // Arithmetic of the AVX2 force and wall loops (doc/performance.md, "Float pair loop").
    p.singlePairs = getEnumOrDefault<bool>(schemes, "pairPrecision",
                                           {{"double", false}, {"single", true}}, p.singlePairs);
    // The form of the float force loop (doc/performance.md, "Symmetric pairs").
    p.symmetricPairs = getEnumOrDefault<bool>(schemes, "pairLoop",
                                              {{"gather", false}, {"symmetric", true}},
                                              p.symmetricPairs);
    s.writeVTK = schemes.getOrDefault<bool>("writeVTK", false);

    const io::Dictionary& domain = particles.subDict("domain");
    p.lo = domain.get<Vector2>("min");
    p.hi = domain.get<Vector2>("max");
    if (!p.lo.allFinite()) {
        throw domain.error("min", "must be finite");
    }
    if (!p.hi.allFinite()) {
        throw domain.error("max", "must be finite");
    }
    if (!(p.hi.x() > p.lo.x() && p.hi.y() > p.lo.y())) {
        throw domain.error("max", "domain box is empty");
    }
    {
        // The cell grid of the neighbour search, in double, before CellList allocates it.
        const double support =
            (p.kernel == kernels::KernelType::wendlandC2 ? 2.0 : 3.0) * p.h + p.skin * p.h;
        const Vector2 size = p.hi - p.lo;
        const double cells = limits::cellGridCells(size.x(), size.y(), support);
        if (!(cells <= limits::maxCells)) {
            std::ostringstream box;
            box << "the domain box (" << showValue(p.lo.x()) << ", " << showValue(p.lo.y())
                << ") - (" << showValue(p.hi.x()) << ", " << showValue(p.hi.y()) << ") at dx = "
                << showValue(p.dx) << " gives a cell grid of about "
                << (std::isfinite(cells) ? showValue(cells) : std::string("1e+308 or more"))
                << " cells, more than the limit " << showValue(limits::maxCells);
            // A box of a sane size (below 1e5 m): dx is to blame, else the box.
            const double big = 1e5;
            if (size.x() < big && size.y() < big) {
                throw particles.error("dx", box.str() + " (check dx)");
            }
            const bool lo = std::abs(p.lo.x()) > big || std::abs(p.lo.y()) > big;
            throw domain.error(lo ? "min" : "max", box.str());
        }
    }
    // A basin's solids: the wall check measures the exact distance to them.
    if (std::shared_ptr<const generation::SolidGeometry> solids = generation::readSolids(particles)) {
        p.wallDistance = [solids](const Vector2& x) { return solids->signedDistance(x); };
    }
    // A step 1e-6 of the acoustic step is a collapse, not a slow run.
    p.minDeltaT = 1e-6 * p.cfl * p.h / p.eos.c0;

    boundaries::OpenBoundaryParams& o = s.open;
    o.inflow = readZone(particles, "inflow");
    o.outflow = readZone(particles, "outflow");
    for (const char* name : {"inflow", "outflow"}) {
        const boundaries::BufferZone& z = name == std::string("inflow") ? o.inflow : o.outflow;
        if (!z.active) {
            continue;
        }
        const io::Dictionary& d = particles.subDict(name);
        if (!(z.bedY + z.depth < p.hi.y() && z.bedY > p.lo.y())) {
            throw d.error("depth", "buffer level " + showValue(z.bedY + z.depth) +
                                       " m (bed " + showValue(z.bedY) + " m) lies outside the "
                                       "domain box " + showValue(p.lo.y()) + " .. " +
                                       showValue(p.hi.y()) + " m");
        }
        if (!(z.xStart >= p.lo.x() && z.xEnd <= p.hi.x())) {
            throw d.error(z.xStart >= p.lo.x() ? "xEnd" : "xStart",
                          "the buffer zone " + showValue(z.xStart) + " .. " +
                              showValue(z.xEnd) + " lies outside the domain box " +
                              showValue(p.lo.x()) + " .. " + showValue(p.hi.x()));
        }
    }
    if (o.outflow.active && particles.subDict("outflow").found("tailgate")) {
        const io::Dictionary& out = particles.subDict("outflow");
        if (!out.isDict("tailgate")) {
            throw out.error("tailgate", "must be a dictionary { timeScale; fluidMass; }");
        }
        const io::Dictionary& tg = out.subDict("tailgate");
        tg.checkKeys({"timeScale", "fluidMass"});
        o.tailgate.active = true;
        o.tailgate.timeScale = getPositive<double>(tg, "timeScale");
        o.tailgate.targetMass = getPositive<double>(tg, "fluidMass");
        if (!(o.tailgate.timeScale <= limits::maxTailgateTimeScale)) {
            throw tg.error("timeScale", "must be at most " +
                                            showValue(limits::maxTailgateTimeScale) +
                                            " s, found " + showValue(o.tailgate.timeScale));
        }
        // No more water than the domain box could hold: a target beyond it would drain the
        // flume at the clamp (3 U2) for ever.
        const double full = p.eos.rho0 * (p.hi.x() - p.lo.x()) * (p.hi.y() - p.lo.y());
        if (!(o.tailgate.targetMass <= full)) {
            throw tg.error("fluidMass", showValue(o.tailgate.targetMass) +
                                            " kg/m is more water than the domain box holds (" +
                                            showValue(full) + " kg/m at rho0)");
        }
        if (!(o.outflow.velocity > 0)) {
            throw out.error("velocity", "a tailgate needs an outflow velocity above 0 (it "
                                        "sets the velocity from U2, up to 3 U2)");
        }
    }
    if (o.inflow.active && particles.subDict("inflow").found("variableHeightFlowRate")) {
        const io::Dictionary& in = particles.subDict("inflow");
        if (!in.isDict("variableHeightFlowRate")) {
            throw in.error("variableHeightFlowRate",
                           "must be a dictionary { flowRate; bandStart; bandEnd; }");
        }
        const io::Dictionary& vh = in.subDict("variableHeightFlowRate");
        vh.checkKeys({"flowRate", "bandStart", "bandEnd"});
        boundaries::VariableHeightInflow& v = o.variableHeight;
        v.active = true;
        v.flowRate = getPositive<double>(vh, "flowRate");
        v.bandStart = finite(vh, "bandStart");
        v.bandEnd = finite(vh, "bandEnd");
        v.maxDepth = p.hi.y() - o.inflow.bedY - p.dx;
        const double qMax = limits::maxVelocity * (p.hi.y() - p.lo.y());
        if (!(v.flowRate <= qMax)) {
            throw vh.error("flowRate", showValue(v.flowRate) + " m2/s is more than the limit " +
                                           showValue(limits::maxVelocity) +
                                           " m/s times the domain's height (" +
                                           showValue(qMax) + " m2/s)");
        }
        if (!(v.bandStart >= o.inflow.xEnd)) {
            throw vh.error("bandStart", "the level band must start downstream of the inflow "
                                        "buffer (xEnd " + showValue(o.inflow.xEnd) +
                                            " m), found " + showValue(v.bandStart) + " m");
        }
        if (!(v.bandEnd >= v.bandStart + p.dx && v.bandEnd <= p.hi.x())) {
            throw vh.error("bandEnd", "must lie between bandStart + dx (" +
                                          showValue(v.bandStart + p.dx) + " m) and the domain "
                                          "box's end " + showValue(p.hi.x()) + " m, found " +
                                          showValue(v.bandEnd) + " m");
        }
        if (!(v.maxDepth > p.dx)) {
            throw in.error("bedY", "no room for a variable-height inflow between the bed " +
                                       showValue(o.inflow.bedY) + " m and the domain top " +
                                       showValue(p.hi.y()) + " m");
        }
    }
    o.dx = p.dx;
    o.rho0 = p.eos.rho0;
    o.c0 = p.eos.c0;
    o.g = std::abs(p.g.y());
    return s;
}

namespace {

std::string wallTime(double seconds) {
    std::ostringstream o;
    if (!std::isfinite(seconds) || seconds > 3.15e7 * 1e3) {
        o << "over 1000 years";
    } else if (seconds > 86400 * 2) {
        o << showValue(seconds / 86400) << " days";
    } else if (seconds > 7200) {
        o << showValue(seconds / 3600) << " hours";
    } else {
        o << showValue(seconds) << " s";
    }
    return o.str();
}

} // namespace

RunEstimate estimateRun(const io::Time& runTime, const Settings& settings,
                        const ParticleSet& ps) {
    const solvers::SchemeParams& p = settings.scheme;
    double uMax = 0;
    for (std::size_t i = 0; i < ps.size(); ++i) {
        uMax = std::max(uMax, std::hypot(ps.velocity[i].x(), ps.velocity[i].y()));
    }
    for (const auto* z : {&settings.open.inflow, &settings.open.outflow}) {
        if (z->active) {
            uMax = std::max(uMax, std::abs(z->velocity));
        }
    }
    RunEstimate e;
    // As WcsphScheme::stableDeltaT at the start: acoustic-viscous and force limits.
    const double c = std::max(p.eos.c0, 10 * uMax);
    const double dtForce = std::sqrt(p.h / std::max(std::abs(p.g.y()), 1e-300));
    e.dtStable = p.cfl * std::min(dtForce, p.h / (c + uMax));
    if (uMax > 0) {
        e.dtStable = std::min(e.dtStable, p.skin > 0 ? p.skin * p.h / uMax : e.dtStable);
    }
    e.dtLimitCfl1 = std::min(dtForce, p.h / (c + uMax));
    const double span = runTime.endTime() - runTime.value();
    const auto& ctl = runTime.controls();
    if (runTime.adjustTimeStep()) {
        e.dt = std::min(e.dtStable, ctl.maxDeltaT() > 0 ? ctl.maxDeltaT() : e.dtStable);
        e.limitedBy = ctl.maxDeltaT() > 0 && ctl.maxDeltaT() < e.dtStable ? "maxDeltaT"
                                                                           : "endTime";
    } else {
        e.dt = runTime.initialDeltaT();
        e.limitedBy = "deltaT";
    }
    e.steps = span / e.dt;
    e.wallSeconds = e.steps * static_cast<double>(ps.size()) /
                    (particleStepsPerThread * std::max(1, omp_get_max_threads()));
    return e;
}

void checkRunLength(const io::Time& runTime, const Settings& settings, const ParticleSet& ps) {
    const RunEstimate e = estimateRun(runTime, settings, ps);
    const auto& ctl = runTime.controls();
    if (!runTime.adjustTimeStep() && e.dt > e.dtLimitCfl1) {
        throw ctl.error("deltaT", "a fixed deltaT of " + showValue(e.dt) +
                                      " s is above the stable step " +
                                      showValue(e.dtLimitCfl1) +
                                      " s (CFL 1: h / (c0 + max speed), sqrt(h / |g|)); use "
                                      "adjustTimeStep yes or a deltaT below " +
                                      showValue(settings.scheme.cfl * e.dtLimitCfl1) + " s");
    }
    std::ostringstream what;
    what << "the run from " << showValue(runTime.value()) << " to endTime "
         << showValue(runTime.endTime()) << " s at deltaT about " << showValue(e.dt)
         << " s needs about " << showValue(e.steps) << " time steps";
    if (!(e.steps <= limits::maxSteps)) {
        const std::string key = e.limitedBy;
        std::string why = what.str() + ", more than the limit " + showValue(limits::maxSteps) +
                          " (about " + wallTime(e.wallSeconds) + " of wall time at " +
                          showValue(particleStepsPerThread) + " particle-steps/s per thread)";
        if (key == "maxDeltaT") {
            why = "maxDeltaT " + showValue(ctl.maxDeltaT()) + " s: " + why;
        } else if (key == "deltaT") {
            why = "a fixed deltaT of " + showValue(e.dt) + " s: " + why;
        }
        throw ctl.error(key, why + "; the run is not started");
    }
    if (e.steps > limits::warnSteps) {
        std::cout << "\n--> wcsph Warning : " << what.str() << ", about "
                  << wallTime(e.wallSeconds) << " of wall time at "
                  << showValue(particleStepsPerThread) << " particle-steps/s per thread\n"
                  << std::endl;
    }
}

CutLimits cutLimits(const Settings& settings) {
    const solvers::SchemeParams& sp = settings.scheme;
    const Scalar halo = solvers::WcsphScheme::haloWidth(sp);
    const Scalar inf = std::numeric_limits<Scalar>::infinity();
    return {settings.open.inflow.active ? settings.open.inflow.xEnd + sp.dx : -inf,
            settings.open.outflow.active ? settings.open.outflow.xStart - halo - sp.dx : inf,
            halo};
}

} // namespace wcsph::solver
