#pragma once
/// \file Physics.hpp
/// \brief The WCSPH equations as side-effect-free pair and particle functions
/// (Federico et al. 2012 / delta-SPH of Antuono et al. 2010, Marrone et al. 2011).
///
/// Notation: i receives the sum, j is its neighbour; rIJ = r_i - r_j, uIJ = u_i - u_j;
/// grad_i W_ij = rIJ * F (F <= 0, see kernels/Kernels.hpp); V_j = m_j / rho_j.
///   continuity   d rho_i/dt = rho_i SUM_j uIJ . gradW V_j  + density diffusion
///   momentum     d u_i/dt   = -1/rho_i SUM_j (p_i + p_j) gradW V_j
///                             + alpha h c0 rho0/rho_i SUM_j pi_ij gradW V_j + g
///                pi_ij      = uIJ . rIJ / (|rIJ|^2 + eta^2),  eta^2 = 0.01 h^2
///   diffusion    delta h c0 SUM_j 2 (rho_j - rho_i - (rho^H_j - rho^H_i)) (-r^2 F)/(r^2+eta^2) V_j
///                with rho^H_j - rho^H_i = rho0 g . (r_j - r_i) / c0^2 (Fourtakas et al. 2019),
///                or without the hydrostatic part (Molteni & Colagrossi 2009).
///   EOS          p = c0^2 (rho - rho0)
/// The alpha term acts on all pairs (no switch for approaching pairs) so that it is the
/// Laplacian viscosity nu = alpha h c0 / 8 in 2D.

#include "core/Types.hpp"

namespace wcsph::sph {

/// Linear equation of state.
struct EosParams {
    Scalar rho0 = 1000; ///< reference density [kg/m3]
    Scalar c0 = 10;     ///< numerical sound speed [m/s]
};

inline Scalar pressure(Scalar rho, const EosParams& e) { return e.c0 * e.c0 * (rho - e.rho0); }
inline Scalar density(Scalar p, const EosParams& e) { return e.rho0 + p / (e.c0 * e.c0); }

enum class DensityDiffusion { none, molteniColagrossi, fourtakas };

/// Constants of the pair terms, precomputed once per run.
struct PairParams {
    Scalar eta2 = 0;         ///< (0.1 h)^2 [m2]
    Scalar viscCoeff = 0;    ///< alpha h c0 rho0 [kg/(m s^2)... per unit rho]
    Scalar diffCoeff = 0;    ///< 2 delta h c0 [m2/s]
    Scalar hydroCoeff = 0;   ///< rho0 / c0^2 (times g . r gives rho^H difference)
    Vector2 g = Vector2(0, -9.81);
    bool hydrostaticDiffusion = true;
};

/// Continuity (divergence) term of one pair, without the rho_i factor: uIJ . gradW V_j.
inline Scalar continuityTerm(const Vector2& uIJ, const Vector2& gradW, Scalar Vj) {
    return uIJ.dot(gradW) * Vj;
}

/// Pressure term of one pair (to be divided by rho_i): -(p_i + p_j) gradW V_j.
inline Vector2 pressureTerm(Scalar pI, Scalar pJ, const Vector2& gradW, Scalar Vj) {
    return -(pI + pJ) * Vj * gradW;
}

/// pi_ij = uIJ . rIJ / (r^2 + eta^2): the artificial-viscosity kernel of a pair [1/s].
inline Scalar viscousPi(const Vector2& uIJ, const Vector2& rIJ, Scalar r2, Scalar eta2) {
    return uIJ.dot(rIJ) / (r2 + eta2);
}

/// Density-diffusion term of one pair: 2 delta h c0 (drho_dyn) (-r^2 F)/(r^2 + eta^2) V_j.
inline Scalar diffusionTerm(Scalar rhoI, Scalar rhoJ, const Vector2& rIJ, Scalar r2, Scalar F,
                            Scalar Vj, const PairParams& pp) {
    Scalar dRho = rhoJ - rhoI;
    if (pp.hydrostaticDiffusion) {
        // rho^H_j - rho^H_i = rho0 g.(r_j - r_i)/c0^2 = -rho0 g.rIJ / c0^2
        dRho += pp.hydroCoeff * pp.g.dot(rIJ);
    }
    return pp.diffCoeff * dRho * (-r2 * F) / (r2 + pp.eta2) * Vj;
}

} // namespace wcsph::sph
