#include "SolverSettings.hpp"

#include "core/Args.hpp"
#include "io/dictionary/DictionaryChecks.hpp"

#include <cmath>

namespace wcsph::solver {

namespace {

/// sphSchemes shifting { type none | sun2017; coefficient 0.2; antiClumping 0.2;
/// nearSurface 0.9; freeSurface 0.6; maxShift 0.1; } (sph/physics/ShiftingPair.hpp).
sph::ShiftingParams readShifting(const io::Dictionary& d) {
    d.checkKeys({"type", "coefficient", "antiClumping", "nearSurface", "freeSurface", "maxShift"});
    sph::ShiftingParams s;
    s.active = io::getEnumOrDefault<bool>(d, "type", {{"none", false}, {"sun2017", true}}, false);
    s.coefficient = io::getInRangeOrDefault(d, "coefficient", 0.0, 2.0, s.coefficient);
    s.antiClumping = io::getInRangeOrDefault(d, "antiClumping", 0.0, 1.0, s.antiClumping);
    s.freeSurface = io::getInRangeOrDefault(d, "freeSurface", 0.0, 1.0, s.freeSurface);
    s.nearSurface = io::getInRangeOrDefault(d, "nearSurface", s.freeSurface, 1.0, s.nearSurface);
    s.maxShift = io::getInRangeOrDefault(d, "maxShift", 0.0, 0.5, s.maxShift);
    return s;
}

using io::getEnumOrDefault;
using io::getInRangeOrDefault;
using io::getPositive;
using io::showValue;

boundaries::BufferZone readZone(const io::Dictionary& pp, const std::string& name) {
    boundaries::BufferZone z;
    if (!pp.isDict(name)) {
        return z;
    }
    const io::Dictionary& d = pp.subDict(name);
    z.active = true;
    z.xStart = d.get<double>("xStart");
    z.xEnd = d.get<double>("xEnd");
    z.depth = getPositive<double>(d, "depth");
    z.velocity = d.get<double>("velocity");
    z.layers = d.getOrDefault<int>("layers", 4);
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
                       "fieldPrecision", "shifting"});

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
    p.eos.rho0 = getPositive<double>(physical, "rho0");
    p.g = physical.get<Vector2>("g");
    p.eos.c0 = getPositive<double>(particles, "c0");

    const io::Dictionary visc = schemes.subDictOrEmpty("viscosity");
    visc.checkKeys({"alpha"});
    p.alpha = io::getAtLeastOrDefault(visc, "alpha", 0.0, 0.02);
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
    walls.checkKeys({"slip"});
    p.slip = getEnumOrDefault<boundaries::WallSlip>(
        walls, "slip",
        {{"free", boundaries::WallSlip::freeSlip}, {"no", boundaries::WallSlip::noSlip}},
        boundaries::WallSlip::freeSlip);
    p.shifting = readShifting(schemes.subDictOrEmpty("shifting"));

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
    if (!(cfl > 0 && cfl <= 1)) {
        const std::string why = "CFL number must be in (0, 1], found " + showValue(cfl) +
                                (cfl > 1 ? " (CFL above 1 is unstable)" : "");
        throw(inControl ? controlDict.error("maxCo", why) : schemes.error("cfl", why));
    }
    p.cfl = cfl;
    p.densityBand = io::getPositiveOrDefault(schemes, "densityBand", 0.1);
    p.skin = getInRangeOrDefault(schemes, "skin", 0.0, 1.0, 0.1); // a fraction of h
    p.wallCheckInterval = schemes.getOrDefault<int>("wallCheckInterval", 50);
    // Storage precision of velocity, rho and p (positions are always double).
    p.singleFields = getEnumOrDefault<bool>(schemes, "fieldPrecision",
                                            {{"double", false}, {"single", true}}, false);
    s.writeVTK = schemes.getOrDefault<bool>("writeVTK", false);

    const io::Dictionary& domain = particles.subDict("domain");
    p.lo = domain.get<Vector2>("min");
    p.hi = domain.get<Vector2>("max");
    if (!(p.hi.x() > p.lo.x() && p.hi.y() > p.lo.y())) {
        throw domain.error("max", "domain box is empty");
    }
    // A step 1e-6 of the acoustic step is a collapse, not a slow run.
    p.minDeltaT = 1e-6 * p.cfl * p.h / p.eos.c0;

    boundaries::OpenBoundaryParams& o = s.open;
    o.inflow = readZone(particles, "inflow");
    o.outflow = readZone(particles, "outflow");
    o.dx = p.dx;
    o.rho0 = p.eos.rho0;
    o.c0 = p.eos.c0;
    o.g = std::abs(p.g.y());
    o.bedY = 0;
    return s;
}

} // namespace wcsph::solver
