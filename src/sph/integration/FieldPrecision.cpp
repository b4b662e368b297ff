#include "sph/integration/FieldPrecision.hpp"

namespace wcsph::sph {

namespace {

/// v rounded to the nearest float.
inline double toFloat(double v) { return static_cast<double>(static_cast<float>(v)); }

inline void roundParticle(ParticleSet& ps, std::size_t i) {
    ps.velocity[i] = Vector2(toFloat(ps.velocity[i].x()), toFloat(ps.velocity[i].y()));
    ps.rho[i] = toFloat(ps.rho[i]);
    ps.p[i] = toFloat(ps.p[i]);
}

} // namespace

void FieldPrecision::store(ParticleSet& ps) const {
    if (!single_) {
        return;
    }
    const auto n = static_cast<std::ptrdiff_t>(ps.size());
#pragma omp parallel for schedule(static) if (n > 2048)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        roundParticle(ps, static_cast<std::size_t>(i));
    }
}

void FieldPrecision::store(ParticleSet& ps, const std::vector<std::uint32_t>& which) const {
    if (!single_) {
        return;
    }
    for (const std::uint32_t k : which) {
        roundParticle(ps, k);
    }
}

} // namespace wcsph::sph
