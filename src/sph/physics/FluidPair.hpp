#pragma once
/// \file FluidPair.hpp
/// \brief The WCSPH pair terms of one particle i and one neighbour j (fluid, buffer or wall
/// ghost), written once for every path: T is double (the scalar loop) or a simd vector of
/// neighbours (the masked loops), S the scalar type of particle i (Federico et al. 2012 /
/// delta-SPH of Antuono et al. 2010, Marrone et al. 2011; SWIFT's hydro_iact.h idea).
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
/// The alpha term acts on all pairs (no switch for approaching pairs) so that it is the
/// Laplacian viscosity nu = alpha h c0 / 8 in 2D.
///
/// The operations and their order are those of the solver's loops since issue 4: the same
/// data flow gives the same FMA contractions, so every path is bitwise what it was.

#include "sph/kernels/Simd.hpp"

#include <cstdint>
#include <type_traits>

namespace wcsph::sph {

enum class DensityDiffusion { none, molteniColagrossi, fourtakas };

/// Constants of the pair terms, precomputed once per run; S = double, or float for the float
/// pair loops (singlePrecision below).
template <class S = double> struct FluidPairParams {
    S s2 = 0;        ///< support^2 of the kernel [m2]
    S eta2 = 0;      ///< (0.1 h)^2 [m2]
    S viscCoeff = 0; ///< alpha h c0 rho0 [kg/(m s)]
    S diffCoeff = 0; ///< 2 delta h c0 [m2/s] (0: no diffusion)
    S hgx = 0, hgy = 0; ///< rho0 g / c0^2 [kg/m4] for the Fourtakas diffusion, else 0
    S gx = 0, gy = -9.81; ///< gravity [m/s2]
    S h = 0;         ///< smoothing length [m]
};

/// Velocity, density and pressure of one particle (S) or of the lanes of neighbours (T).
template <class T> struct PairState {
    T ux, uy; ///< velocity [m/s]
    T rho;    ///< density [kg/m3]
    T p;      ///< pressure [Pa]
};

/// The pair sums of one particle, per lane.
template <class T> struct FluidSums {
    T div{};        ///< SUM uIJ . gradW V_j [1/s]
    T px{}, py{};   ///< SUM -(p_i + p_j) gradW V_j [Pa/m]
    T vx{}, vy{};   ///< SUM pi_ij gradW V_j [1/(m s)]
    T diff{};       ///< SUM (rho_j - rho_i - hydrostatic part) (-r^2 F)/(r^2+eta^2) V_j
    T piMax{};      ///< max |pi_ij| [1/s]
};

/// Adds the terms of pair (i, j) to s. rx, ry = rIJ, r2 = |rIJ|^2, FV = F(r2) V_j, already
/// zero on lanes outside the support (mask 'in'; simd::AllLanes in the scalar loop).
template <class S, class T, class M>
[[gnu::always_inline]] inline void fluidPair(const PairState<S>& i, const PairState<T>& j,
                                             T rx, T ry, T r2, T FV, M in,
                                             const FluidPairParams<S>& c, FluidSums<T>& s) {
    const T gx = rx * FV; // grad_i W_ij V_j
    const T gy = ry * FV;
    const T uxIJ = i.ux - j.ux;
    const T uyIJ = i.uy - j.uy;
    s.div += uxIJ * gx + uyIJ * gy;
    const T pSum = i.p + j.p;
    // One reciprocal for the viscous and the diffusion terms.
    const T inv = S(1) / (r2 + c.eta2);
    const T piIJ = (uxIJ * rx + uyIJ * ry) * inv;
    if constexpr (std::is_same_v<kernels::simd::ElementOf<T>, float>) {
        // Float lanes: pressure and viscous terms in one sum (px holds px + viscCoeff vx, vx
        // stays 0), two accumulators fewer, so that the 8-float loop keeps its sums in the 16
        // AVX2 registers. The viscous part (~2 % of the pressure part in a jump) then carries
        // float's round-off of the sum, 6e-8 of the pressure part.
        const T t = c.viscCoeff * piIJ - pSum;
        s.px += t * gx;
        s.py += t * gy;
    } else {
        s.px -= pSum * gx;
        s.py -= pSum * gy;
        s.vx += piIJ * gx;
        s.vy += piIJ * gy;
    }
    s.piMax = kernels::simd::maxOf(s.piMax, kernels::simd::absKept(piIJ, in));
    // rho_j - rho_i - (rho^H_j - rho^H_i), rho^H_j - rho^H_i = -rho0 g.rIJ/c0^2
    const T dRho = (j.rho - i.rho) + (c.hgx * rx + c.hgy * ry);
    s.diff += dRho * (-r2 * FV) * inv;
}

/// The lanes of s summed in a fixed order (the result depends on the data only).
template <class T> [[gnu::always_inline]] inline auto laneSums(const FluidSums<T>& s) {
    using S = kernels::simd::ElementOf<T>;
    namespace simd = kernels::simd;
    return FluidSums<S>{simd::sum(s.div),  simd::sum(s.px), simd::sum(s.py), simd::sum(s.vx),
                        simd::sum(s.vy),   simd::sum(s.diff), simd::maxLane(s.piMax)};
}

/// The lanes of s summed in double, in a fixed order (the float loops: each lane holds the
/// float sum of about 6 neighbours, the lanes are added in double).
template <class T> [[gnu::always_inline]] inline FluidSums<double> laneSumsDouble(const FluidSums<T>& s) {
    namespace simd = kernels::simd;
    return FluidSums<double>{simd::sumDouble(s.div),  simd::sumDouble(s.px),
                             simd::sumDouble(s.py),   simd::sumDouble(s.vx),
                             simd::sumDouble(s.vy),   simd::sumDouble(s.diff),
                             static_cast<double>(simd::maxLane(s.piMax))};
}

/// The support cut on r^2 for float lanes. Lattice nodes at exactly the support radius (4 dx
/// for the Gaussian at h = 4/3 dx, where F does not vanish) must stay inside whatever the
/// round-off: r^2 in float carries up to about 2e-7 relative (rIJ rounded once from double,
/// squared, summed), so the cut is widened by 1e-6 relative, 5e-7 of the radius (the double
/// cut: 1e-10). Pairs of a moving flow that lie within that sliver of the support radius
/// count in the float loops and not in the double ones; for the C0 Gaussian each such pair
/// is worth e^-9 = 1.2e-4 of a near pair's F.
inline float floatCut(double s2) { return static_cast<float>(s2 * (1 + 1e-6)); }

/// The constants rounded to float, for the float pair loops (the cut: floatCut).
inline FluidPairParams<float> singlePrecision(const FluidPairParams<double>& c) {
    FluidPairParams<float> f;
    f.s2 = floatCut(c.s2);
    f.eta2 = static_cast<float>(c.eta2);
    f.viscCoeff = static_cast<float>(c.viscCoeff);
    f.diffCoeff = static_cast<float>(c.diffCoeff);
    f.hgx = static_cast<float>(c.hgx);
    f.hgy = static_cast<float>(c.hgy);
    f.gx = static_cast<float>(c.gx);
    f.gy = static_cast<float>(c.gy);
    f.h = static_cast<float>(c.h);
    return f;
}

/// Rates of particle i from its summed terms.
template <class S> struct FluidRates {
    S ax, ay; ///< acceleration [m/s2]
    S drho;   ///< density rate [kg/(m3 s)]
};
template <class S>
[[gnu::always_inline]] inline FluidRates<S> fluidRates(const PairState<S>& i,
                                                       const FluidSums<S>& s,
                                                       const FluidPairParams<S>& c) {
    const S invRho = S(1) / i.rho;
    return {invRho * (s.px + c.viscCoeff * s.vx) + c.gx,
            invRho * (s.py + c.viscCoeff * s.vy) + c.gy, i.rho * s.div + c.diffCoeff * s.diff};
}

} // namespace wcsph::sph
