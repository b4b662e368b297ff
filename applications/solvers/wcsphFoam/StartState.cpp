#include "StartState.hpp"

#include "core/BedProfile.hpp"

#include "core/Args.hpp"
#include "core/Error.hpp"
#include "io/dictionary/Dictionary.hpp"
#include "io/fields/ParticleFields.hpp"

#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <unordered_map>

namespace wcsph::solver {

namespace fs = std::filesystem;

namespace {

std::string point(const Vector2& x) {
    std::ostringstream s;
    s << std::setprecision(8) << '(' << x.x() << ", " << x.y() << ')';
    return s.str();
}

/// Refuse, before the first step, particles that the run could never start from: outside
/// the domain box of constant/particleProperties (the cell grid) or, for fluid, deep behind
/// a wall (below the bed, or outside the side walls of a tank). Without this the scheme
/// would stop at t = start as a "divergence" and write a failed.<time>/ folder into the case
/// for what is an input error. The wall margin (one dx behind the wall surface) is wider
/// than the scheme's crossing test (half a dx), so a state the run itself wrote is never
/// refused on restart.
std::string num(double v) {
    std::ostringstream s;
    s << std::setprecision(6) << v;
    return s.str();
}

/// The values of every particle as input: mass, density, pressure, velocity, id, mirror
/// point. Each refusal names the field file (and line for ascii), the particle index, id and
/// kind, the value and the range, before anything runs or is written.
void checkStartValues(const fs::path& particlesDir, const ParticleSet& ps,
                      const Settings& settings, const Vector2& lo, const Vector2& hi) {
    const solvers::SchemeParams& p = settings.scheme;
    const double rho0 = p.eos.rho0;
    const double band = p.densityBand;
    const double c0 = p.eos.c0;
    const auto fail = [&](std::size_t i, const std::string& field, const std::string& why) {
        const fs::path file = particlesDir / field;
        throw InputError(file.string(), io::fieldValueLine(file, i), "",
                         "particle " + std::to_string(i) + " (id " + std::to_string(ps.id[i]) +
                             ", " + kindName(ps.kind[i]) + "): " + why +
                             "; the run is not started");
    };
    std::unordered_map<Label, std::size_t> seen;
    seen.reserve(ps.size());
    for (std::size_t i = 0; i < ps.size(); ++i) {
        const bool fluid = ps.kind[i] == ParticleKind::fluid;
        if (!(std::isfinite(ps.mass[i]) && ps.mass[i] > 0)) {
            fail(i, "mass", "mass " + num(ps.mass[i]) + " must be positive");
        }
        const double rho = ps.rho[i];
        const bool wall = ps.kind[i] == ParticleKind::wall;
        // Wall ghosts get their density and pressure from their mirror points before the
        // first step (a written state holds negative ghost densities where the
        // extrapolated pressure is negative): finite is all they need.
        if (wall && !std::isfinite(rho)) {
            fail(i, "rho", "density " + num(rho) + " is not a finite number");
        }
        if (!wall && !(std::isfinite(rho) && rho > 0)) {
            fail(i, "rho", "density " + num(rho) +
                               (fluid ? " is outside rho0 (1 +/- " + num(band) + ") = " +
                                            num(rho0 * (1 - band)) + " .. " +
                                            num(rho0 * (1 + band))
                                      : std::string(" must be positive")));
        }
        if (fluid && !(rho >= rho0 * (1 - band) && rho <= rho0 * (1 + band))) {
            fail(i, "rho", "density " + num(rho) + " is outside rho0 (1 +/- " + num(band) +
                               ") = " + num(rho0 * (1 - band)) + " .. " +
                               num(rho0 * (1 + band)) + " (sphSchemes densityBand)");
        }
        if (!std::isfinite(ps.p[i])) {
            fail(i, "p", "pressure " + num(ps.p[i]) + " is not a finite number");
        }
        const Vector2& u = ps.velocity[i];
        const double speed = std::hypot(u.x(), u.y());
        if (!(u.allFinite() && speed < c0)) {
            fail(i, "U", "speed " + num(speed) + " m/s is not below c0 = " + num(c0) +
                             " m/s (constant/particleProperties)");
        }
        if (ps.id[i] < 0) {
            fail(i, "id", "id " + std::to_string(ps.id[i]) + " must be >= 0");
        }
        const auto [it, fresh] = seen.emplace(ps.id[i], i);
        if (!fresh) {
            fail(i, "id", "id " + std::to_string(ps.id[i]) + " is also the id of particle " +
                              std::to_string(it->second) + ": ids must be unique");
        }
        if (ps.kind[i] == ParticleKind::wall) {
            const Vector2& m = ps.mirror[i];
            if (!(m.allFinite() && m.x() >= lo.x() && m.x() <= hi.x() && m.y() >= lo.y() &&
                  m.y() <= hi.y())) {
                fail(i, "mirror", "mirror point " + point(m) + " is outside the domain box " +
                                      point(lo) + " - " + point(hi) +
                                      " of constant/particleProperties");
            }
        }
    }
}

void checkStartParticles(const io::Time& runTime, const fs::path& particlesDir,
                         const ParticleSet& ps, const Settings& settings,
                         const fs::path& caseDir) {
    const fs::path propsFile =
        caseFile(caseDir.empty() ? runTime.caseDir() : caseDir, "constant/particleProperties");
    const auto props = io::Dictionary::read(propsFile);
    const io::Dictionary& domain = props.subDict("domain");
    const Vector2 lo = domain.get<Vector2>("min");
    const Vector2 hi = domain.get<Vector2>("max");
    const double dx = props.get<double>("dx");
    const bool tank = props.getOrDefault<std::string>("type", "channel") == "tank";
    const double length = tank ? props.get<double>("length") : 0.0;
    const fs::path positions = particlesDir / "positions";
    // A basin's bed (jumpGenerate's polyline); y = 0 otherwise.
    const std::vector<Vector2> bed =
        props.found("bed") ? props.get<std::vector<Vector2>>("bed") : std::vector<Vector2>{};

    for (std::size_t i = 0; i < ps.size(); ++i) {
        const Vector2& x = ps.position[i];
        std::string why;
        if (!x.allFinite() || !(x.x() >= lo.x() && x.x() <= hi.x() && x.y() >= lo.y() && x.y() <= hi.y())) {
            why = "is outside the domain box " + point(lo) + " - " + point(hi) +
                  " of constant/particleProperties";
        } else if (ps.kind[i] == ParticleKind::fluid && x.y() < bedLevel(bed, x.x()) - dx) {
            why = "is below the bed (y = " + num(bedLevel(bed, x.x())) +
                  "): fluid must start on the fluid side of the walls";
        } else if (ps.kind[i] == ParticleKind::fluid && tank &&
                   (x.x() < -dx || x.x() > length + dx)) {
            std::ostringstream s;
            s << "is outside the tank walls (x = 0 and x = " << length
              << "): fluid must start on the fluid side of the walls";
            why = s.str();
        }
        if (!why.empty()) {
            throw InputError(positions.string(), io::fieldValueLine(positions, i), "",
                             "particle " + std::to_string(i) + " (id " +
                                 std::to_string(ps.id[i]) + ", " + kindName(ps.kind[i]) +
                                 ") at " + point(x) + " " + why +
                                 "; the run is not started");
        }
    }
    checkStartValues(particlesDir, ps, settings, lo, hi);
}

} // namespace

ParticleSet readStartParticles(const io::Time& runTime, const Settings& settings,
                               const fs::path& caseDir) {
    const fs::path dir = caseFile(runTime.caseDir(), runTime.startName() + "/particles");
    std::cout << "Reading particles from " << runTime.startName() << "/particles" << std::endl;
    ParticleSet ps = io::readParticles(dir);
    if (ps.count(ParticleKind::fluid) == 0) {
        throw Error((dir / "kind").string() + ": no fluid particles in the case");
    }
    checkStartParticles(runTime, dir, ps, settings, caseDir);
    return ps;
}

void readBufferState(const io::Time& runTime, const ParticleSet& ps,
                     boundaries::OpenBoundaries& open) {
    const fs::path file = caseFile(runTime.caseDir(), runTime.startName() + "/uniform/buffers");
    if (!fs::exists(file)) {
        open.setNextId(ps.nextId());
        return;
    }
    const auto d = io::Dictionary::read(file);
    auto& c = open.counters();
    open.setNextId(d.get<Label>("nextId"));
    c.entered = d.get<Label>("entered");
    c.created = d.get<Label>("created");
    c.toOutlet = d.get<Label>("toOutlet");
    c.removed = d.get<Label>("removed");
    c.backflow = d.getOrDefault<Label>("backflow", 0);
    c.massIn = d.get<double>("massIn");
    c.massOut = d.get<double>("massOut");
    if (open.nextId() < ps.nextId()) {
        throw d.error("nextId", "smaller than the largest particle id + 1 (" +
                                    std::to_string(ps.nextId()) + ")");
    }
}

} // namespace wcsph::solver
