#include "boundaries/inletOutlet/InflowBuffer.hpp"

namespace wcsph::boundaries {

void InflowBuffer::impose(ParticleSet& ps) const {
    const sph::EosParams eos = p_.eos();
    const Scalar level = p_.bedY + p_.inflow.depth;
    for (std::size_t i = 0; i < ps.size(); ++i) {
        if (ps.kind[i] == ParticleKind::inlet) {
            const Scalar pr = p_.rho0 * p_.g * (level - ps.position[i].y());
            ps.p[i] = pr;
            ps.rho[i] = sph::density(pr, eos);
            ps.velocity[i] = Vector2(p_.inflow.velocity, 0);
        }
    }
}

void InflowBuffer::advect(ParticleSet& ps, const std::vector<Vector2>& x0, Scalar dt) const {
    for (std::size_t i = 0; i < ps.size(); ++i) {
        if (ps.kind[i] == ParticleKind::inlet) {
            ps.position[i] = x0[i] + Vector2(dt * p_.inflow.velocity, 0);
        }
    }
}

bool InflowBuffer::release(ParticleSet& ps, std::size_t i, BufferCounters& c) {
    const Scalar x = ps.position[i].x();
    if (!p_.inflow.active || !(x >= p_.inflow.xEnd)) {
        return false;
    }
    ps.kind[i] = ParticleKind::fluid;
    ++c.entered;
    c.massIn += ps.mass[i];
    // Refill one lattice span upstream, same row: keeps the buffer a full lattice.
    const Vector2 xNew(x - p_.inflow.layers * p_.dx, ps.position[i].y());
    ps.add(xNew, ps.velocity[i], ps.rho[i], ps.p[i], ps.mass[i], ParticleKind::inlet, nextId_++);
    ++c.created;
    return true;
}

} // namespace wcsph::boundaries
