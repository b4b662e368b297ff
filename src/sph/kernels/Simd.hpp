#pragma once
/// \file Simd.hpp
/// \brief Explicit SIMD types for the pair loops (GCC/Clang vector extensions), and the few
/// lane operations the pair functions need, for vectors and for plain scalars alike.
///
/// Vd<W> holds W doubles, W = 2 (SSE2) or 4 (AVX2), to match the instruction set of the
/// function that uses them (sph/neighbours/SimdDispatch.hpp compiles each loop once per
/// instruction set and picks one at run time). Wider-than-native vectors are lowered lane by
/// lane by GCC, so the width must match. The loops are written with these instead of
/// '#pragma omp simd': GCC 12 kept the omp simd reductions in memory (in-order scalar adds)
/// or did not vectorise the masked loop at all for AVX2, and was slower than scalar code.
///
/// Every operation below also takes a plain double (or float): the scalar pair loop calls
/// the same pair functions with T = double and the mask AllLanes (the loop has already
/// branched on the support), so one pair function serves every path.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>

// The vector types are only ever used inside inline functions: no ABI crosses a call.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"

namespace wcsph::kernels::simd {

template <class E, int W> struct Pack {
    using Int = std::conditional_t<sizeof(E) == 8, std::int64_t, std::int32_t>;
    typedef E V __attribute__((vector_size(W * sizeof(E))));
    typedef Int I __attribute__((vector_size(W * sizeof(E))));
};
/// W doubles, and the integer mask vector of the same shape.
template <int W> using Vd = typename Pack<double, W>::V;
template <int W> using Vi = typename Pack<double, W>::I;
/// W floats: the single-precision pair loops (sphSchemes pairPrecision single) run 8 floats
/// in the registers where the double loops run 4 doubles.
template <int W> using Vf = typename Pack<float, W>::V;

/// Element type of a vector (or the scalar itself).
template <class V> using Elem = std::remove_cvref_t<decltype(std::declval<V>()[0])>;
template <class V> struct ElemOf {
    using type = Elem<V>;
};
template <class V>
    requires std::is_arithmetic_v<V>
struct ElemOf<V> {
    using type = V;
};
template <class V> using ElementOf = typename ElemOf<V>::type;

/// Lanes of a vector type (1 for a scalar).
template <class V> inline constexpr int lanes = static_cast<int>(sizeof(V) / sizeof(ElementOf<V>));
/// The integer vector of the same shape as the (floating-point) vector V.
template <class V> using IntOf = typename Pack<ElementOf<V>, lanes<V>>::I;

/// The mask of a pair that the scalar loop has already found inside the support.
struct AllLanes {};

/// Unaligned load of lanes<V> consecutive values (one value for a scalar).
template <class V> [[gnu::always_inline]] inline V load(const ElementOf<V>* p) {
    if constexpr (std::is_arithmetic_v<V>) {
        return *p;
    } else {
        V v;
        __builtin_memcpy(&v, p, sizeof(v));
        return v;
    }
}
/// xi - x[j .. j + lanes): the differences taken in the element type of x (double), then
/// rounded to V's (float for the single-precision loops). Relative positions in float are
/// exact to float's 6e-8 of the distance, where absolute positions in float would carry
/// 6e-8 of the distance from the origin (3e-5 dx at 1 m with dx = 2 mm).
template <class V, class E>
[[gnu::always_inline]] inline V differenceFrom(E xi, const E* x) {
    if constexpr (std::is_same_v<ElementOf<V>, E>) {
        return xi - load<V>(x);
    } else {
        // Two vectors of E (each as many lanes as half of V), converted and joined: with
        // AVX2, two vsubpd, two vcvtpd2ps and one vinsertf128.
        constexpr int half = lanes<V> / 2;
        typedef E Wide __attribute__((vector_size(half * sizeof(E))));
        typedef ElementOf<V> Narrow __attribute__((vector_size(half * sizeof(ElementOf<V>))));
        const Narrow lo = __builtin_convertvector(xi - load<Wide>(x), Narrow);
        const Narrow hi = __builtin_convertvector(xi - load<Wide>(x + half), Narrow);
        if constexpr (half == 4) {
            return __builtin_shufflevector(lo, hi, 0, 1, 2, 3, 4, 5, 6, 7);
        } else {
            static_assert(half == 2, "float lanes: 4 or 8");
            return __builtin_shufflevector(lo, hi, 0, 1, 2, 3);
        }
    }
}
/// Lane sum in double, lanes in a fixed order (the float loops accumulate per lane in float,
/// over about 6 neighbours a lane, and add the lanes in double).
template <class V> [[gnu::always_inline]] inline double sumDouble(V v) {
    if constexpr (std::is_arithmetic_v<V>) {
        return static_cast<double>(v);
    } else {
        double s = static_cast<double>(v[0]);
        for (int l = 1; l < lanes<V>; ++l) {
            s += static_cast<double>(v[l]);
        }
        return s;
    }
}
/// 0, 1, 2, ... as integer lanes.
template <class I> [[gnu::always_inline]] inline I iota() {
    I v{};
    for (int l = 0; l < lanes<I>; ++l) {
        v[l] = l;
    }
    return v;
}
/// op folded over the lanes from the first to the last (a fixed order: results must depend
/// on the data only); a scalar is its own fold.
template <class V, class Op> [[gnu::always_inline]] inline auto foldLanes(V v, Op op) {
    if constexpr (std::is_arithmetic_v<V>) {
        return v;
    } else {
        auto s = v[0];
        for (int l = 1; l < lanes<V>; ++l) {
            s = op(s, v[l]);
        }
        return s;
    }
}
/// Lane sum.
template <class V> [[gnu::always_inline]] inline auto sum(V v) {
    return foldLanes(v, [](auto a, auto b) { return a + b; });
}
/// v where the mask lane is all ones, +0 where it is zero: a bitwise and, because GCC lowers
/// a vector select on a combined mask lane by lane with branches (seen for AVX-512).
template <class V, class I> [[gnu::always_inline]] inline V keep(V v, I mask) {
    return (V)((I)v & mask);
}
template <class V> [[gnu::always_inline]] inline V keep(V v, AllLanes) { return v; }
/// |v| where the mask is set, +0 elsewhere (the sign bit cleared along with the mask).
template <class V, class I> [[gnu::always_inline]] inline V absKept(V v, I mask) {
    return keep(v, mask & std::numeric_limits<ElementOf<I>>::max());
}
template <class V> [[gnu::always_inline]] inline V absKept(V v, AllLanes) { return std::abs(v); }
/// max(a, b) per lane in the form the compiler maps onto maxpd (std::max for scalars).
template <class V> [[gnu::always_inline]] inline V maxOf(V a, V b) {
    if constexpr (std::is_arithmetic_v<V>) {
        return std::max(a, b);
    } else {
        return a > b ? a : b;
    }
}
/// The largest lane.
template <class V> [[gnu::always_inline]] inline auto maxLane(V v) {
    return foldLanes(v, [](auto a, auto b) { return a > b ? a : b; });
}
/// The lane numbers 0, 1, ... as values of V: a floating-point compare is one instruction
/// at every width (SSE2 has no 64-bit integer compare).
template <class V> [[gnu::always_inline]] inline V laneNumbers() {
    return __builtin_convertvector(iota<IntOf<V>>(), V);
}

} // namespace wcsph::kernels::simd

#pragma GCC diagnostic pop
