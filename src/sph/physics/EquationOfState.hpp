#pragma once
/// \file EquationOfState.hpp
/// \brief The linear equation of state p = c0^2 (rho - rho0) and its inverse.

#include "core/Types.hpp"

namespace wcsph::sph {

/// Linear equation of state.
struct EosParams {
    Scalar rho0 = 1000; ///< reference density [kg/m3]
    Scalar c0 = 10;     ///< numerical sound speed [m/s]
};

/// p(rho) [Pa].
inline Scalar pressure(Scalar rho, const EosParams& e) { return e.c0 * e.c0 * (rho - e.rho0); }
/// rho(p) [kg/m3], the inverse: what walls and buffers set from an imposed pressure.
inline Scalar density(Scalar p, const EosParams& e) { return e.rho0 + p / (e.c0 * e.c0); }

} // namespace wcsph::sph
