#include "boundaries/inletOutlet/InflowBuffer.hpp"

namespace wcsph::boundaries {

bool InflowBuffer::release(ParticleSet& ps, std::size_t i, BufferCounters& c) {
    const Scalar x = ps.position[i].x();
    if (!zone_.active || !(x >= zone_.xEnd)) {
        return false;
    }
    ps.kind[i] = ParticleKind::fluid;
    ++c.entered;
    c.massIn += ps.mass[i];
    // Refill one lattice span upstream, same row: keeps the buffer a full lattice.
    const Vector2 xNew(x - zone_.layers * p_.dx, ps.position[i].y());
    ps.add(xNew, ps.velocity[i], ps.rho[i], ps.p[i], ps.mass[i], ParticleKind::inlet, nextId_++);
    ++c.created;
    return true;
}

} // namespace wcsph::boundaries
