#pragma once
/// \file SymplecticIntegrator.hpp
/// \brief Leimkuhler's two-stage symplectic position-Verlet step, as in DualSPHysics
/// (physics.md 4.1). With the rates at t^n (predictor) and at t^{n+1/2} (corrector):
///   predict:  rho^{n+1/2} = rho^n + dt/2 drho^n,  u^{n+1/2} = u^n + dt/2 a^n,
///             x^{n+1/2} = x^n + dt/2 u^n
///   correct:  u^{n+1} = u^n + dt a^{n+1/2},  x^{n+1} = x^n + dt/2 (u^n + u^{n+1}),
///             rho^{n+1} = rho^n (2 - eps) / (2 + eps),  eps = -(drho^{n+1/2} / rho^{n+1/2}) dt
/// and p = p(rho) at each stage. Only fluid particles move; walls and buffers are set by
/// their own classes. The state at t^n is kept here between the two stages.

#include "core/Types.hpp"
#include "particles/ParticleSet.hpp"
#include "sph/integration/ParticleRates.hpp"
#include "sph/physics/EquationOfState.hpp"

#include <vector>

namespace wcsph::sph {

class SymplecticIntegrator {
public:
    explicit SymplecticIntegrator(const EosParams& eos = {}) : eos_(eos) {}

    /// Keep the state at t^n, then move the fluid to t^{n+1/2}.
    void predict(ParticleSet& ps, const ParticleRates& rates, Scalar dt);
    /// From the state at t^n to t^{n+1} with the rates at t^{n+1/2}.
    void correct(ParticleSet& ps, const ParticleRates& rates, Scalar dt) const;

    /// Positions at t^n (the buffers advect from them).
    const std::vector<Vector2>& positionAtStart() const { return positionN_; }
    std::size_t bytes() const;

private:
    EosParams eos_;
    std::vector<Vector2> positionN_; ///< x^n [m]
    std::vector<Vector2> velocityN_; ///< u^n [m/s]
    std::vector<Scalar> densityN_;   ///< rho^n [kg/m3]
};

} // namespace wcsph::sph
