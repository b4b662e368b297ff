#include "SolverSettings.hpp"

#include <cmath>
#include <sstream>

namespace wcsph::solver {

namespace {

/// A number as the user would write it (6 significant digits, no trailing zeros).
std::string show(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
}

Vector2 readGravity(const io::Dictionary& d) {
    return d.get<Vector2>("g");
}

boundaries::BufferZone readZone(const io::Dictionary& pp, const std::string& name) {
    boundaries::BufferZone z;
    if (!pp.isDict(name)) {
        return z;
    }
    const io::Dictionary& d = pp.subDict(name);
    z.active = true;
    z.xStart = d.get<double>("xStart");
    z.xEnd = d.get<double>("xEnd");
    z.depth = d.get<double>("depth");
    z.velocity = d.get<double>("velocity");
    z.layers = d.getOrDefault<int>("layers", 4);
    if (!(z.xEnd > z.xStart)) {
        throw d.error("xEnd", "must be greater than xStart");
    }
    if (!(z.depth > 0)) {
        throw d.error("depth", "must be positive");
    }
    return z;
}

} // namespace

Settings readSettings(const std::filesystem::path& caseDir, const io::Dictionary& controlDict) {
    Settings s;
    const auto physical = io::Dictionary::read(caseDir / "constant" / "physicalProperties");
    physical.checkKeys({"rho0", "g", "nu", "FoamFile"});
    const auto particles = io::Dictionary::read(caseDir / "constant" / "particleProperties");
    const auto schemes = io::Dictionary::read(caseDir / "system" / "sphSchemes");
    schemes.checkKeys({"kernel", "hByDx", "cfl", "viscosity", "densityDiffusion", "walls",
                       "densityBand", "skin", "writeVTK", "wallCheckInterval",
                       "fieldPrecision"});

    solvers::SchemeParams& p = s.scheme;
    const std::string kernel = schemes.getChoiceOrDefault(
        "kernel", kernels::kernelNames(), kernels::RenormalisedGaussian::name);
    p.kernel = kernel == kernels::WendlandC2::name ? kernels::KernelType::wendlandC2
                                                   : kernels::KernelType::renormalisedGaussian;
    p.dx = particles.get<double>("dx");
    if (!(p.dx > 0)) {
        throw particles.error("dx", "must be positive, found " + show(p.dx));
    }
    const double defaultHByDx =
        p.kernel == kernels::KernelType::wendlandC2 ? 2.0 : 4.0 / 3.0;
    const double hByDx = schemes.getOrDefault<double>("hByDx", defaultHByDx);
    if (!(hByDx >= 0.5 && hByDx <= 4)) {
        throw schemes.error("hByDx", "must be between 0.5 and 4, found " + show(hByDx));
    }
    p.h = hByDx * p.dx;
    p.eos.rho0 = physical.get<double>("rho0");
    if (!(p.eos.rho0 > 0)) {
        throw physical.error("rho0", "must be positive, found " + show(p.eos.rho0));
    }
    p.g = readGravity(physical);
    p.eos.c0 = particles.get<double>("c0");
    if (!(p.eos.c0 > 0)) {
        throw particles.error("c0", "must be positive, found " + show(p.eos.c0));
    }

    const io::Dictionary visc = schemes.subDictOrEmpty("viscosity");
    visc.checkKeys({"alpha"});
    p.alpha = visc.getOrDefault<double>("alpha", 0.02);
    if (!(p.alpha >= 0)) {
        throw visc.error("alpha", "must be >= 0, found " + show(p.alpha));
    }
    const io::Dictionary diff = schemes.subDictOrEmpty("densityDiffusion");
    diff.checkKeys({"type", "delta"});
    const std::string dType = diff.getChoiceOrDefault(
        "type", {"none", "molteniColagrossi", "fourtakas"}, "fourtakas");
    p.diffusion = dType == "none"                ? sph::DensityDiffusion::none
                  : dType == "molteniColagrossi" ? sph::DensityDiffusion::molteniColagrossi
                                                 : sph::DensityDiffusion::fourtakas;
    p.delta = diff.getOrDefault<double>("delta", 0.1);
    if (!(p.delta >= 0 && p.delta <= 1)) {
        throw diff.error("delta", "must be between 0 and 1, found " + show(p.delta));
    }
    const io::Dictionary walls = schemes.subDictOrEmpty("walls");
    walls.checkKeys({"slip"});
    const std::string slip = walls.getChoiceOrDefault("slip", {"free", "no"}, "free");
    p.slip = slip == "no" ? boundaries::WallSlip::noSlip : boundaries::WallSlip::freeSlip;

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
                                                 show(cfl) + "); give only one");
        }
        cfl = c;
    }
    if (!(cfl > 0 && cfl <= 1)) {
        const std::string why = "CFL number must be in (0, 1], found " + show(cfl) +
                                (cfl > 1 ? " (CFL above 1 is unstable)" : "");
        throw(inControl ? controlDict.error("maxCo", why) : schemes.error("cfl", why));
    }
    p.cfl = cfl;
    p.densityBand = schemes.getOrDefault<double>("densityBand", 0.1);
    if (!(p.densityBand > 0)) {
        throw schemes.error("densityBand", "must be positive, found " + show(p.densityBand));
    }
    p.skin = schemes.getOrDefault<double>("skin", 0.1);
    if (!(p.skin >= 0 && p.skin <= 1)) {
        throw schemes.error("skin", "must be between 0 and 1 (fraction of h)");
    }
    p.wallCheckInterval = schemes.getOrDefault<int>("wallCheckInterval", 50);
    // Storage precision of velocity, rho and p (positions are always double).
    p.singleFields =
        schemes.getChoiceOrDefault("fieldPrecision", {"double", "single"}, "double") == "single";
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
