#include "boundaries/inletOutlet/InflowBuffer.hpp"

#include <algorithm>
#include <cmath>

namespace wcsph::boundaries {

InflowBuffer::InflowBuffer(const OpenBoundaryParams& p)
    : BufferRegion(p, p.inflow, ParticleKind::inlet), variable_(p.variableHeight) {
    rows_ = p.dx > 0 ? static_cast<int>(std::lround(zone_.depth / p.dx)) : 0;
    if (variable_.active) {
        setLevel(zone_.depth);
    }
}

void InflowBuffer::setLevel(Scalar waterDepth) {
    if (!variable_.active || !(p_.dx > 0)) {
        return;
    }
    const Scalar dx = p_.dx;
    const Scalar rowsMax = std::max<Scalar>(1, std::floor(variable_.maxDepth / dx));
    const Scalar r = std::isfinite(waterDepth) ? std::round(waterDepth / dx) : rows_;
    rows_ = static_cast<int>(std::clamp<Scalar>(r, 1, rowsMax));
    zone_.depth = rows_ * dx;
    zone_.velocity = variable_.flowRate / zone_.depth;
}

void InflowBuffer::addColumn(ParticleSet& ps, Scalar x, BufferCounters& c) {
    const sph::EosParams eos = p_.eos();
    const Scalar level = zone_.bedY + zone_.depth;
    for (int k = 0; k < rows_; ++k) {
        // The lattice rows of jumpGenerate's buffer, with its hydrostatic mass rho dx^2.
        const Vector2 xNew(x, zone_.bedY + (k + 0.5) * p_.dx);
        const Scalar pr = std::max<Scalar>(0, p_.rho0 * p_.g * (level - xNew.y()));
        const Scalar rho = sph::density(pr, eos);
        ps.add(xNew, Vector2(zone_.velocity, 0), rho, pr, rho * p_.dx * p_.dx,
               ParticleKind::inlet, nextId_++);
        ++c.created;
    }
}

bool InflowBuffer::release(ParticleSet& ps, std::size_t i, BufferCounters& c) {
    const Scalar x = ps.position[i].x();
    if (!zone_.active || !(x >= zone_.xEnd)) {
        return false;
    }
    ps.kind[i] = ParticleKind::fluid;
    ++c.entered;
    c.massIn += ps.mass[i];
    if (variable_.active) {
        // Every row of a column reaches xEnd in the same step (they move together); the
        // bottom row's particle refills the whole column, at the rows of the level now.
        if (ps.position[i].y() < zone_.bedY + p_.dx) {
            addColumn(ps, x - zone_.layers * p_.dx, c);
        }
        return true;
    }
    // Refill one lattice span upstream, same row: keeps the buffer a full lattice.
    const Vector2 xNew(x - zone_.layers * p_.dx, ps.position[i].y());
    ps.add(xNew, ps.velocity[i], ps.rho[i], ps.p[i], ps.mass[i], ParticleKind::inlet, nextId_++);
    ++c.created;
    return true;
}

} // namespace wcsph::boundaries
