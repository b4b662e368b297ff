#include "sph/integration/SymplecticIntegrator.hpp"

namespace wcsph::sph {

void SymplecticIntegrator::predict(ParticleSet& ps, const ParticleRates& rates, Scalar dt) {
    const std::size_t n = ps.size();
    positionN_.resize(n);
    velocityN_.resize(n);
    densityN_.resize(n);
    const Scalar half = 0.5 * dt;
    const auto sn = static_cast<std::ptrdiff_t>(n);
    const EosParams eos = eos_;
#pragma omp parallel for schedule(static) if (sn > 2048)
    for (std::ptrdiff_t i = 0; i < sn; ++i) {
        positionN_[i] = ps.position[i];
        velocityN_[i] = ps.velocity[i];
        densityN_[i] = ps.rho[i];
        if (ps.kind[i] != ParticleKind::fluid) {
            continue;
        }
        ps.rho[i] = densityN_[i] + half * rates.densityRate[i];
        ps.p[i] = pressure(ps.rho[i], eos);
        ps.velocity[i] = velocityN_[i] + half * rates.acceleration[i];
        ps.position[i] = positionN_[i] + half * velocityN_[i];
    }
}

void SymplecticIntegrator::correct(ParticleSet& ps, const ParticleRates& rates, Scalar dt) const {
    const auto sn = static_cast<std::ptrdiff_t>(ps.size());
    const Scalar half = 0.5 * dt;
    const EosParams eos = eos_;
#pragma omp parallel for schedule(static) if (sn > 2048)
    for (std::ptrdiff_t i = 0; i < sn; ++i) {
        if (ps.kind[i] != ParticleKind::fluid) {
            continue;
        }
        const Vector2 u1 = velocityN_[i] + dt * rates.acceleration[i];
        ps.position[i] = positionN_[i] + half * (velocityN_[i] + u1);
        ps.velocity[i] = u1;
        const Scalar eps = -(rates.densityRate[i] / ps.rho[i]) * dt;
        ps.rho[i] = densityN_[i] * (2.0 - eps) / (2.0 + eps);
        ps.p[i] = pressure(ps.rho[i], eos);
    }
}

std::size_t SymplecticIntegrator::bytes() const {
    return (positionN_.capacity() + velocityN_.capacity()) * sizeof(Vector2) +
           densityN_.capacity() * sizeof(Scalar);
}

} // namespace wcsph::sph
