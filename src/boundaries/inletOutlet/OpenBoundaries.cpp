#include "boundaries/inletOutlet/OpenBoundaries.hpp"

#include <algorithm>
#include <cmath>

namespace wcsph::boundaries {

Scalar OpenBoundaries::controlOutflow(Scalar fluidMass) {
    if (!hasTailgate()) {
        return outflow_.velocity();
    }
    const Tailgate& t = p_.tailgate;
    const BufferZone& z = p_.outflow;
    const Scalar u =
        z.velocity + (fluidMass - t.targetMass) / (p_.rho0 * z.depth * t.timeScale);
    const Scalar uMax = t.maxFactor * std::abs(z.velocity);
    outflow_.setVelocity(std::clamp<Scalar>(u, 0, uMax));
    return outflow_.velocity();
}

void OpenBoundaries::impose(ParticleSet& ps) const {
    inflow_.impose(ps);
    outflow_.impose(ps);
}

void OpenBoundaries::advect(ParticleSet& ps, const std::vector<Vector2>& x0, Scalar dt) const {
    inflow_.advect(ps, x0, dt);
    outflow_.advect(ps, x0, dt);
}

void OpenBoundaries::transfer(ParticleSet& ps) {
    const std::size_t n = ps.size();
    remove_.assign(n, 0);
    bool anyRemoved = false;
    // One pass, so that the counters (massOut from both buffers) add in index order.
    for (std::size_t i = 0; i < n; ++i) {
        const ParticleKind k = ps.kind[i];
        const Scalar x = ps.position[i].x();
        bool remove = false;
        if (k == ParticleKind::inlet) {
            inflow_.release(ps, i, counters_);
        } else if (k == ParticleKind::fluid) {
            if (!outflow_.capture(ps, i, counters_) && inflow_.holdsBackflow(x)) {
                remove = true;
                ++counters_.backflow;
            }
        } else if (k == ParticleKind::outlet && outflow_.passed(x)) {
            remove = true;
            ++counters_.removed;
        }
        if (remove) {
            remove_[i] = 1;
            anyRemoved = true;
            counters_.massOut += ps.mass[i];
        }
    }
    if (anyRemoved) {
        remove_.resize(ps.size(), 0); // appended particles are kept
        ps.removeIf(remove_);
    }
}

} // namespace wcsph::boundaries
