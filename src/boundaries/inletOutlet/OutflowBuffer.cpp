#include "boundaries/inletOutlet/OutflowBuffer.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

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

void OutflowBuffer::impose(ParticleSet& ps) const {
    const Scalar eta = level(ps);
    imposeHydrostatic(ps, eta, true);
    if (!zone_.active || !zone_.fluidProfile) {
        return;
    }
    // The profile of the fluid arriving: mean u per 2 dx bin above the bed, over the band.
    const Scalar bin = 2 * p_.dx;
    const Scalar from = zone_.xStart - 4 * p_.dx;
    const auto nBins = static_cast<std::size_t>(std::max<Scalar>(1, std::ceil((eta - zone_.bedY) / bin)));
    std::vector<Scalar> sum(nBins, 0);
    std::vector<int> count(nBins, 0);
    Scalar total = 0;
    int n = 0;
    for (std::size_t i = 0; i < ps.size(); ++i) {
        const Vector2& x = ps.position[i];
        if (ps.kind[i] != ParticleKind::fluid || !(x.x() >= from && x.x() < zone_.xStart)) {
            continue;
        }
        const Scalar u = ps.velocity[i].x();
        const Scalar y = std::max<Scalar>(0, x.y() - zone_.bedY);
        const auto b = std::min(nBins - 1, static_cast<std::size_t>(y / bin));
        sum[b] += u;
        ++count[b];
        total += u;
        ++n;
    }
    const Scalar mean = n > 0 ? total / n : 0;
    if (!(mean > 0)) {
        return; // no forward flow arriving: the uniform velocity stays
    }
    // Bins without fluid take the nearest bin below that has some (the top of the water).
    std::vector<Scalar> shape(nBins, 1);
    Scalar last = 1;
    for (std::size_t b = 0; b < nBins; ++b) {
        if (count[b] > 0) {
            last = std::clamp<Scalar>(sum[b] / count[b] / mean, 0, 3);
        }
        shape[b] = last;
    }
    for (std::size_t i = 0; i < ps.size(); ++i) {
        if (ps.kind[i] == ParticleKind::outlet) {
            const Scalar y = std::max<Scalar>(0, ps.position[i].y() - zone_.bedY);
            const auto b = std::min(nBins - 1, static_cast<std::size_t>(y / bin));
            ps.velocity[i] = Vector2(zone_.velocity * shape[b], 0);
        }
    }
}

void OutflowBuffer::advect(ParticleSet& ps, const std::vector<Vector2>& x0, Scalar dt) const {
    if (!zone_.fluidProfile) {
        BufferRegion::advect(ps, x0, dt);
        return;
    }
    const auto n = static_cast<std::ptrdiff_t>(ps.size());
#pragma omp parallel for schedule(static) if (n > 4096)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        if (ps.kind[i] == ParticleKind::outlet) {
            ps.position[i] = x0[i] + Vector2(dt * ps.velocity[i].x(), 0);
        }
    }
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
