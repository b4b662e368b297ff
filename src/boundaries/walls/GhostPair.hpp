#pragma once
/// \file GhostPair.hpp
/// \brief The pair term of the ghost-wall interpolation: one wall node and one neighbour j
/// (T: double, simd::Vd<W> or simd::Vf<W>), Shepard sums with the hydrostatic correction per neighbour.

#include "sph/kernels/Simd.hpp"
#include "sph/physics/FluidPair.hpp"

namespace wcsph::boundaries {

template <class S> struct GhostPairParams {
    S gx, gy; ///< gravity [m/s2]
};

/// Per-lane sums of the interpolation at one node.
template <class T> struct ShepardSums {
    T w{};          ///< SUM W V_j
    T p{};          ///< SUM (p_j + rho_j g . (r_k - r_j)) W V_j
    T ux{}, uy{};   ///< SUM u_j W V_j
};

/// Adds neighbour j to the sums of wall particle k; (dxk, dyk) = r_k - r_j, wV = W V_j,
/// zero outside the support.
template <class S, class T>
[[gnu::always_inline]] inline void ghostPair(T wV, T dxk, T dyk, const sph::PairState<T>& j,
                                             const GhostPairParams<S>& c, ShepardSums<T>& s) {
    s.w += wV;
    // Hydrostatic correction per neighbour: p_j + rho_j g . (r_k - r_j).
    s.p += (j.p + j.rho * (c.gx * dxk + c.gy * dyk)) * wV;
    s.ux += j.ux * wV;
    s.uy += j.uy * wV;
}

template <class T> [[gnu::always_inline]] inline auto laneSums(const ShepardSums<T>& s) {
    namespace simd = kernels::simd;
    return ShepardSums<simd::ElementOf<T>>{simd::sum(s.w), simd::sum(s.p), simd::sum(s.ux),
                                           simd::sum(s.uy)};
}
/// The lanes summed in double (the float loops).
template <class T> [[gnu::always_inline]] inline ShepardSums<double> laneSumsDouble(const ShepardSums<T>& s) {
    namespace simd = kernels::simd;
    return ShepardSums<double>{simd::sumDouble(s.w), simd::sumDouble(s.p), simd::sumDouble(s.ux),
                               simd::sumDouble(s.uy)};
}

} // namespace wcsph::boundaries
