#include "StartState.hpp"

#include "core/Args.hpp"
#include "core/Error.hpp"
#include "io/dictionary/Dictionary.hpp"
#include "io/fields/ParticleFields.hpp"

#include <iomanip>
#include <iostream>
#include <sstream>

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
void checkStartParticles(const io::Time& runTime, const fs::path& particlesDir,
                         const ParticleSet& ps) {
    const fs::path propsFile = caseFile(runTime.caseDir(), "constant/particleProperties");
    const auto props = io::Dictionary::read(propsFile);
    const io::Dictionary& domain = props.subDict("domain");
    const Vector2 lo = domain.get<Vector2>("min");
    const Vector2 hi = domain.get<Vector2>("max");
    const double dx = props.get<double>("dx");
    const bool tank = props.getOrDefault<std::string>("type", "channel") == "tank";
    const double length = tank ? props.get<double>("length") : 0.0;
    const fs::path positions = particlesDir / "positions";

    for (std::size_t i = 0; i < ps.size(); ++i) {
        const Vector2& x = ps.position[i];
        std::string why;
        if (!(x.x() >= lo.x() && x.x() <= hi.x() && x.y() >= lo.y() && x.y() <= hi.y())) {
            why = "is outside the domain box " + point(lo) + " - " + point(hi) +
                  " of constant/particleProperties";
        } else if (ps.kind[i] == ParticleKind::fluid && x.y() < -dx) {
            why = "is below the bed (y = 0): fluid must start on the fluid side of the walls";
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
}

} // namespace

ParticleSet readStartParticles(const io::Time& runTime) {
    const fs::path dir = caseFile(runTime.caseDir(), runTime.startName() + "/particles");
    std::cout << "Reading particles from " << runTime.startName() << "/particles" << std::endl;
    ParticleSet ps = io::readParticles(dir);
    if (ps.count(ParticleKind::fluid) == 0) {
        throw Error((dir / "kind").string() + ": no fluid particles in the case");
    }
    checkStartParticles(runTime, dir, ps);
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
