#include "boundaries/inletOutlet/BufferRegion.hpp"

#include <algorithm>

namespace wcsph::boundaries {

// The scans below visit every particle for the few of the buffer (a 4-row band): parallel
// from a few thousand particles on, where they would otherwise be a serial share of the step.
void BufferRegion::advect(ParticleSet& ps, const std::vector<Vector2>& x0, Scalar dt) const {
    const auto n = static_cast<std::ptrdiff_t>(ps.size());
#pragma omp parallel for schedule(static) if (n > 4096)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        if (ps.kind[i] == kind_) {
            ps.position[i] = x0[i] + Vector2(dt * zone_.velocity, 0);
        }
    }
}

void BufferRegion::imposeHydrostatic(ParticleSet& ps, Scalar level, bool clampAtZero) const {
    const sph::EosParams eos = p_.eos();
    const auto n = static_cast<std::ptrdiff_t>(ps.size());
#pragma omp parallel for schedule(static) if (n > 4096)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        if (ps.kind[i] == kind_) {
            const Scalar pr = p_.rho0 * p_.g * (level - ps.position[i].y());
            ps.p[i] = clampAtZero ? std::max<Scalar>(0, pr) : pr;
            ps.rho[i] = sph::density(ps.p[i], eos);
            ps.velocity[i] = Vector2(zone_.velocity, 0);
        }
    }
}

} // namespace wcsph::boundaries
