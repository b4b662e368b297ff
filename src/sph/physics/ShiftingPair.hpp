#pragma once
/// \file ShiftingPair.hpp
/// \brief Particle shifting (Lind et al. 2012; the delta+-SPH form of Sun et al. 2017): after
/// the corrector every fluid particle moves down the gradient of the particle concentration,
///   dr_i = -D SUM_j [1 + R (W_ij / W(dx))^n] grad_i W_ij V_j,   D = C Ma (2h)^2,
/// with Ma = max|u| / c0, C (the 'coefficient', the CFL-like number of Sun et al.) = 0.2,
/// R = 0.2 and n = 4 (the anti-clumping term: it grows steeply when two particles close in
/// below dx). The sum runs over every neighbour, fluid, buffer and wall ghost alike, so a
/// fluid particle that closes in on the ghost lattice of a bed is pushed back into the flow:
/// the fixed ghosts copy the pressure of the fluid that approaches them and give no such
/// push by themselves (doc/validation.md, strong jets).
///
/// Near the free surface the kernel is truncated and the concentration gradient points out
/// of the water: there only the component tangent to the surface is kept (Lind et al.), and
/// a particle whose kernel sum is below 'freeSurface' (a splash, a thin film) is not moved.
/// The kernel sum Gamma_i = W(0) V_i + SUM_j W_ij V_j is ~1 inside the water (walls count).
/// Under a flat surface on the lattice (Gaussian, h = 4/3 dx) it is 0.71 on the top row,
/// 0.953 on the second and 0.997 on the third, and the outward pull of those rows is 0.41,
/// 0.11 and 0.009 (in units of 1/dx). So the surface is a band, not a row: a particle whose
/// sum is below 'nearSurface' (0.9) is a surface particle, and a particle within
/// 'surfaceBand' (1.5 dx) of a surface particle keeps only its tangential shift as well.
/// Without the band the second row moved up every step and lifted the water by half a dx
/// within a second in the still tank and the dam break (issue 11). A threshold on the sum
/// alone cannot replace it: raised to 0.99 it also stripped the normal part from particles
/// near the bed under a strong jet, whose sums dip with the very disorder the shift must
/// repair (closest to the bed 0.20 dx against 0.36 dx at Fr1 = 3.5, doc/validation.md).
///
/// Shifting moves particles, not their mass or density, so where it spreads them the water
/// stands taller at the same pressure (the full jump's tailwater rose 4 %). With
/// correctDensity the density follows the volume the shift gives: rho_i (1 - div dr_i), the
/// divergence a third pass (solvers/wcsph/ParticleShifting.hpp, ShiftDivergence).

#include "core/Types.hpp"
#include "sph/kernels/Simd.hpp"

namespace wcsph::sph {

struct ShiftingParams {
    bool active = false;      ///< sphSchemes shifting { type sun2017; }; false: none
    Scalar coefficient = 0.2; ///< C in D = C Ma (2h)^2
    Scalar antiClumping = 0.2; ///< R
    Scalar nearSurface = 0.9; ///< kernel sum below this: a surface particle
    Scalar surfaceBand = 1.5; ///< within this many dx of a surface particle: tangential only
    Scalar freeSurface = 0.6; ///< kernel sum below this: no shift
    Scalar maxShift = 0.1;    ///< largest shift of one step, in dx
    /// The density follows the volume the shift gives a particle: rho_i (1 - div dr)
    /// (solvers/wcsph/ParticleShifting.hpp, ShiftDivergence).
    bool correctDensity = true;
    /// The correction may take a particle into tension (below rho0); false: a spread stops
    /// at rho0 (or at the particle's own density, if already below).
    bool allowTension = false;
    Scalar maxVolumeChange = 0.01; ///< largest |div dr| of one step (relative density change)
    /// > 0: only fluid particles with a wall particle closer than wallBand dx shift (the
    /// rows next to the walls, where the disorder of a strong jet breaks the wall's hold);
    /// 0: every fluid particle. The bulk then keeps the paper's scheme: shifting the whole
    /// water swells it (doc/validation.md, "The bed band").
    Scalar wallBand = 0;
};

/// The sums of one particle over its neighbours, per lane (T = double or a simd vector).
template <class T = Scalar> struct ShiftingSums {
    T gx{}, gy{}; ///< SUM [1 + R (W/W(dx))^4] grad W V_j [1/m]
    T cx{}, cy{}; ///< SUM grad W V_j: the concentration gradient [1/m]
    T gamma{};    ///< SUM W V_j (without the particle itself)
};

/// Adds neighbour j: WV = W(r_ij) V_j and FV = F(r_ij) V_j (grad_i W_ij V_j = rIJ FV), and
/// q = W(r_ij) / W(dx), all already zero on lanes outside the support. (q from W itself, not
/// from WV / V_j: a division per pair cost more than the rest of the pair.)
template <class S, class T>
[[gnu::always_inline]] inline void shiftingPair(T rx, T ry, T WV, T FV, T q, S R,
                                                ShiftingSums<T>& s) {
    const T q2 = q * q;
    const T f = S(1) + R * q2 * q2;
    const T gx = rx * FV;
    const T gy = ry * FV;
    s.gx += f * gx;
    s.gy += f * gy;
    s.cx += gx;
    s.cy += gy;
    s.gamma += WV;
}

/// The lanes of 'sums' added up, in a fixed order.
template <class T> [[gnu::always_inline]] inline ShiftingSums<Scalar> laneSums(const ShiftingSums<T>& s) {
    namespace simd = kernels::simd;
    return {simd::sum(s.gx), simd::sum(s.gy), simd::sum(s.cx), simd::sum(s.cy),
            simd::sum(s.gamma)};
}

/// The same in double for float lanes (each lane sums in float, the lanes in double).
template <class T>
[[gnu::always_inline]] inline ShiftingSums<Scalar> laneSumsDouble(const ShiftingSums<T>& s) {
    namespace simd = kernels::simd;
    return {simd::sumDouble(s.gx), simd::sumDouble(s.gy), simd::sumDouble(s.cx),
            simd::sumDouble(s.cy), simd::sumDouble(s.gamma)};
}

/// The shift of one particle from its sums: D the diffusion coefficient C Ma (2h)^2 [m2],
/// selfW = W(0) V_i, maxShift in metres; inBand: the particle lies within the surface band
/// of a surface particle (only the tangential part is kept, as on the surface itself).
inline Vector2 shiftFrom(const ShiftingSums<Scalar>& s, Scalar D, Scalar selfW, Scalar maxShift,
                         const ShiftingParams& p, bool inBand = false) {
    const Scalar gamma = s.gamma + selfW;
    if (gamma < p.freeSurface) {
        return Vector2::Zero();
    }
    Vector2 d(-D * s.gx, -D * s.gy);
    if (gamma < p.nearSurface || inBand) {
        const Vector2 c(s.cx, s.cy);
        const Scalar len = c.norm();
        if (len > 0) {
            const Vector2 n = -c / len; // out of the water
            d -= d.dot(n) * n;
        }
    }
    const Scalar dl = d.norm();
    if (dl > maxShift) {
        d *= maxShift / dl;
    }
    return d;
}

} // namespace wcsph::sph
