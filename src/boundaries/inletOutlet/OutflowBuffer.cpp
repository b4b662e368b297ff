#include "boundaries/inletOutlet/OutflowBuffer.hpp"

#include <algorithm>

namespace wcsph::boundaries {

Scalar OutflowBuffer::level(const ParticleSet& ps) const {
    Scalar eta = p_.bedY + p_.outflow.depth;
    if (p_.outflow.active) {
        Scalar top = -1e300;
        for (std::size_t i = 0; i < ps.size(); ++i) {
            if (ps.kind[i] == ParticleKind::outlet) {
                top = std::max(top, ps.position[i].y());
            }
        }
        if (top > -1e300) {
            eta = top + 0.5 * p_.dx;
        }
    }
    return eta;
}

void OutflowBuffer::impose(ParticleSet& ps) const {
    const sph::EosParams eos = p_.eos();
    const Scalar eta = level(ps);
    for (std::size_t i = 0; i < ps.size(); ++i) {
        if (ps.kind[i] == ParticleKind::outlet) {
            const Scalar pr = std::max<Scalar>(0, p_.rho0 * p_.g * (eta - ps.position[i].y()));
            ps.p[i] = pr;
            ps.rho[i] = sph::density(pr, eos);
            ps.velocity[i] = Vector2(p_.outflow.velocity, 0);
        }
    }
}

void OutflowBuffer::advect(ParticleSet& ps, const std::vector<Vector2>& x0, Scalar dt) const {
    for (std::size_t i = 0; i < ps.size(); ++i) {
        if (ps.kind[i] == ParticleKind::outlet) {
            ps.position[i] = x0[i] + Vector2(dt * p_.outflow.velocity, 0);
        }
    }
}

bool OutflowBuffer::capture(ParticleSet& ps, std::size_t i, BufferCounters& c) const {
    if (!p_.outflow.active || !(ps.position[i].x() >= p_.outflow.xStart)) {
        return false;
    }
    ps.kind[i] = ParticleKind::outlet;
    ++c.toOutlet;
    return true;
}

} // namespace wcsph::boundaries
