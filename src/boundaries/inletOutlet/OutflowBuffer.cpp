#include "boundaries/inletOutlet/OutflowBuffer.hpp"

#include <algorithm>

namespace wcsph::boundaries {

OutflowBuffer::OutflowBuffer(const OpenBoundaryParams& p)
    : BufferRegion(p, p.outflow, ParticleKind::outlet) {}

Scalar OutflowBuffer::level(const ParticleSet& ps) const {
    Scalar eta = zone_.bedY + zone_.depth;
    if (zone_.active) {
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

bool OutflowBuffer::capture(ParticleSet& ps, std::size_t i, BufferCounters& c) const {
    if (!zone_.active || !(ps.position[i].x() >= zone_.xStart)) {
        return false;
    }
    ps.kind[i] = ParticleKind::outlet;
    ++c.toOutlet;
    return true;
}

} // namespace wcsph::boundaries
