#include "boundaries/inletOutlet/BufferRegion.hpp"

#include <algorithm>

namespace wcsph::boundaries {

void BufferRegion::advect(ParticleSet& ps, const std::vector<Vector2>& x0, Scalar dt) const {
    for (std::size_t i = 0; i < ps.size(); ++i) {
        if (ps.kind[i] == kind_) {
            ps.position[i] = x0[i] + Vector2(dt * zone_.velocity, 0);
        }
    }
}

void BufferRegion::imposeHydrostatic(ParticleSet& ps, Scalar level, bool clampAtZero) const {
    const sph::EosParams eos = p_.eos();
    for (std::size_t i = 0; i < ps.size(); ++i) {
        if (ps.kind[i] == kind_) {
            const Scalar pr = p_.rho0 * p_.g * (level - ps.position[i].y());
            ps.p[i] = clampAtZero ? std::max<Scalar>(0, pr) : pr;
            ps.rho[i] = sph::density(ps.p[i], eos);
            ps.velocity[i] = Vector2(zone_.velocity, 0);
        }
    }
}

} // namespace wcsph::boundaries
