#pragma once
/// \file ParticleRates.hpp
/// \brief The rates of the last force evaluation: what the integrator advances with.

#include "core/Types.hpp"

#include <vector>

namespace wcsph::sph {

/// d u/dt and d rho/dt of every particle (zero for non-fluid particles), at t^n for the
/// predictor and at t^{n+1/2} for the corrector (one buffer each: the predictor has used
/// the first before the second evaluation overwrites it).
struct ParticleRates {
    std::vector<Vector2> acceleration; ///< [m/s2]
    std::vector<Scalar> densityRate;   ///< [kg/(m3 s)]

    void resize(std::size_t n) {
        acceleration.resize(n);
        densityRate.resize(n);
    }
    std::size_t bytes() const {
        return acceleration.capacity() * sizeof(Vector2) + densityRate.capacity() * sizeof(Scalar);
    }
};

} // namespace wcsph::sph
