#pragma once
/// \file Kernels.hpp
/// \brief SPH kernels in 2D as small value types, inlined into the pair loops.
///
/// Each kernel K provides, for a pair at distance r (r2 = r*r):
///   K.support()      radius beyond which W = 0
///   K.W(r2)          kernel value [1/m2]
///   K.F(r2)          gradient factor: grad_i W_ij = rIJ * F(r2), with rIJ = r_i - r_j
///                    (F = (1/r) dW/dr <= 0)
/// Taking r2 avoids a sqrt in the Gaussian, the kernel of the hot path.
///
/// The pair loops of the scheme use the branch-free forms WIn(r2) and FIn(r2): the same
/// functions without the support test (the loop masks pairs beyond the support itself), with
/// no library call, so that '#pragma omp simd' loops vectorise them. They agree with W and F
/// to a few ulp inside the support and stay finite for any r2 >= 0.

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <string>
#include <type_traits>
#include <vector>

namespace wcsph::kernels {

/// Explicit SIMD types for the pair loops (GCC/Clang vector extensions): W doubles per
/// vector, W = 2 (SSE2) or 4 (AVX2) to match the instruction set of the function that uses
/// them (WcsphScheme.cpp compiles the pair loops once per instruction set
/// and picks one at run time). Wider-than-native vectors are lowered lane by lane by GCC, so
/// the width must match. The loops over neighbour ranges are written with these instead of
/// '#pragma omp simd': GCC 12 kept the omp simd reductions in memory (in-order scalar adds)
/// or did not vectorise the masked loop at all for AVX2, and was slower than scalar code.
// The vector types are only ever used inside inline functions: no ABI crosses a call.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"
namespace simd {
template <int W> struct Pack {
    typedef double Vd __attribute__((vector_size(W * sizeof(double))));
    typedef std::int64_t Vi __attribute__((vector_size(W * sizeof(double))));
};
template <int W> using Vd = typename Pack<W>::Vd;
template <int W> using Vi = typename Pack<W>::Vi;
/// Lanes of a vector type.
template <class V> inline constexpr int lanes = static_cast<int>(sizeof(V) / sizeof(double));
/// The integer vector of the same shape as V.
template <class V> using IntOf = Vi<lanes<V>>;

/// Unaligned load of lanes<V> consecutive doubles.
template <class V> [[gnu::always_inline]] inline V load(const double* p) {
    V v;
    __builtin_memcpy(&v, p, sizeof(v));
    return v;
}
/// 0, 1, 2, ... as integer lanes.
template <class I> [[gnu::always_inline]] inline I iota() {
    I v{};
    for (int l = 0; l < lanes<I>; ++l) {
        v[l] = l;
    }
    return v;
}
/// Lane sum in a fixed order (results must depend on the data only).
template <class V> inline auto sum(V v) {
    auto s = v[0];
    for (int l = 1; l < lanes<V>; ++l) {
        s += v[l];
    }
    return s;
}
/// v where the mask lane is all ones, +0 where it is zero: a bitwise and, because GCC lowers
/// a vector select on a combined mask lane by lane with branches (seen for AVX-512).
template <class V, class I> [[gnu::always_inline]] inline V keep(V v, I mask) {
    return (V)((I)v & mask);
}
/// max(a, b) per lane in the form the compiler maps onto maxpd.
template <class V> [[gnu::always_inline]] inline V maxOf(V a, V b) { return a > b ? a : b; }
template <class V> inline double maxLane(V v) {
    double m = v[0];
    for (int l = 1; l < lanes<V>; ++l) {
        m = m > v[l] ? m : v[l];
    }
    return m;
}
} // namespace simd

/// exp(x) for x <= 0 (inputs below -700 give exp(-700)), branch-free and call-free, for a
/// double or a simd::Vd<W> (glibc's vector exp, libmvec, is only declared to the compiler under
/// -ffast-math). Cody-Waite reduction x = k ln2 + r, |r| <= ln2/2, then the degree-13 Taylor
/// polynomial of exp(r) (truncation < 1e-17 relative); 2^k is added to the exponent bits.
/// Against std::exp over [-80, 0]: always within 1 ulp (1e7 random arguments).
template <class T> [[gnu::always_inline]] inline T expNonPositive(T x) {
    constexpr double log2e = 1.4426950408889634;
    constexpr double ln2Hi = 6.93147180369123816490e-01; // ln2 with the low 32 bits zero
    constexpr double ln2Lo = 1.90821492927058770002e-10;
    constexpr double shifter = 0x1.8p52; // adding it rounds to an integer in the low bits
    x = x > -700.0 ? x : T{} - 700.0;
    const T kShifted = x * log2e + shifter;
    const T k = kShifted - shifter;
    const T r = (x - k * ln2Hi) - k * ln2Lo;
    T e = T{} + 1.0 / 6227020800.0; // 1/13!
    e = e * r + 1.0 / 479001600.0;
    e = e * r + 1.0 / 39916800.0;
    e = e * r + 1.0 / 3628800.0;
    e = e * r + 1.0 / 362880.0;
    e = e * r + 1.0 / 40320.0;
    e = e * r + 1.0 / 5040.0;
    e = e * r + 1.0 / 720.0;
    e = e * r + 1.0 / 120.0;
    e = e * r + 1.0 / 24.0;
    e = e * r + 1.0 / 6.0;
    e = e * r + 0.5;
    e = e * r + 1.0;
    e = e * r + 1.0;
    // The low mantissa bits of kShifted hold k (two's complement); << 52 moves k into the
    // exponent field and drops everything else.
    if constexpr (std::is_same_v<T, double>) {
        const std::int64_t scale = std::bit_cast<std::int64_t>(kShifted) << 52;
        return std::bit_cast<double>(std::bit_cast<std::int64_t>(e) + scale);
    } else {
        // A cast between vector types of one size reinterprets the bits (GCC/Clang).
        using I = simd::IntOf<T>;
        const I scale = (I)kShifted << 52;
        return (T)((I)e + scale);
    }
}

/// Gaussian truncated at 3h and shifted so that W(3h) = 0 (C0-continuous), normalised to
/// integrate to exactly 1 on its support (physics.md 3.1):
///   W = [exp(-q^2) - e^-9] / (pi h^2 (1 - 10 e^-9)),  q = r/h <= 3.
/// The gradient is that of the shifted function: dW/dr = -2 r/h^2 exp(-q^2) / norm.
class RenormalisedGaussian {
public:
    static constexpr const char* name = "renormalisedGaussian";
    static constexpr double qMax = 3.0;

    /// The cut is widened by a relative 1e-10 so that lattice nodes lying exactly on the
    /// support circle (4 dx at h = 4/3 dx) are always inside, whatever the round-off: F does
    /// not vanish at 3h (the kernel is C0), so including them or not must not depend on x vs y.
    explicit RenormalisedGaussian(double h)
        : h_(h), invH2_(1.0 / (h * h)), support_(qMax * h),
          support2_(qMax * qMax * h * h * (1.0 + 1e-10)) {
        const double e9 = std::exp(-9.0);
        norm_ = 1.0 / (std::numbers::pi * h * h * (1.0 - 10.0 * e9));
        shift_ = e9;
        fNorm_ = -2.0 * invH2_ * norm_;
    }

    double h() const { return h_; }
    double support() const { return support_; }
    double support2() const { return support2_; }

    double W(double r2) const {
        if (r2 >= support2_) {
            return 0.0;
        }
        const double w = std::exp(-r2 * invH2_) - shift_;
        return w > 0 ? norm_ * w : 0.0;
    }
    double F(double r2) const {
        if (r2 >= support2_) {
            return 0.0;
        }
        return fNorm_ * std::exp(-r2 * invH2_);
    }
    /// W(0), the self contribution of a particle to Shepard sums.
    double W0() const { return norm_ * (1.0 - shift_); }

    /// W without the support test, for the masked pair loops (>= 0 for any r2); T is double
    /// or simd::Vd<W>.
    template <class T> [[gnu::always_inline]] T WIn(T r2) const {
        const T w = expNonPositive(r2 * -invH2_) - shift_;
        if constexpr (std::is_same_v<T, double>) {
            return w > 0 ? norm_ * w : 0.0;
        } else {
            return simd::maxOf(w, T{}) * norm_;
        }
    }
    /// F without the support test, for the masked pair loops.
    template <class T> [[gnu::always_inline]] T FIn(T r2) const {
        return expNonPositive(r2 * -invH2_) * fNorm_;
    }

private:
    double h_, invH2_, support_, support2_;
    double norm_, shift_, fNorm_;
};

/// Wendland C2 in 2D, support 2h: W = 7/(4 pi h^2) (1 - q/2)^4 (2q + 1).
class WendlandC2 {
public:
    static constexpr const char* name = "wendlandC2";
    static constexpr double qMax = 2.0;

    explicit WendlandC2(double h)
        : h_(h), invH_(1.0 / h), support_(2.0 * h), support2_(4.0 * h * h),
          alpha_(7.0 / (4.0 * std::numbers::pi * h * h)) {}

    double h() const { return h_; }
    double support() const { return support_; }
    double support2() const { return support2_; }

    double W(double r2) const {
        if (r2 >= support2_) {
            return 0.0;
        }
        const double q = std::sqrt(r2) * invH_;
        const double a = 1.0 - 0.5 * q;
        const double a2 = a * a;
        return alpha_ * a2 * a2 * (2.0 * q + 1.0);
    }
    /// dW/dr = alpha (-5 q (1 - q/2)^3) / h, so F = dW/dr / r = -5 alpha (1 - q/2)^3 / h^2.
    double F(double r2) const {
        if (r2 >= support2_) {
            return 0.0;
        }
        const double q = std::sqrt(r2) * invH_;
        const double a = 1.0 - 0.5 * q;
        return -5.0 * alpha_ * a * a * a * invH_ * invH_;
    }
    double W0() const { return alpha_; }

    /// W without the support test (0 beyond the support), for the masked pair loops; T is
    /// double or simd::Vd<W>.
    template <class T> [[gnu::always_inline]] T WIn(T r2) const {
        const T q = sqrtLanes(r2) * invH_;
        T a = 1.0 - 0.5 * q;
        a = a > 0.0 ? a : T{};
        const T a2 = a * a;
        return a2 * a2 * (2.0 * q + 1.0) * alpha_;
    }
    /// F without the support test (0 beyond the support), for the masked pair loops.
    template <class T> [[gnu::always_inline]] T FIn(T r2) const {
        const T q = sqrtLanes(r2) * invH_;
        T a = 1.0 - 0.5 * q;
        a = a > 0.0 ? a : T{};
        return a * a * a * (-5.0 * alpha_ * invH_ * invH_);
    }

private:
    template <class T> [[gnu::always_inline]] static T sqrtLanes(T r2) {
        if constexpr (std::is_same_v<T, double>) {
            return std::sqrt(r2);
        } else {
            T q{};
            for (int l = 0; l < simd::lanes<T>; ++l) {
                q[l] = std::sqrt(r2[l]);
            }
            return q;
        }
    }

    double h_, invH_, support_, support2_, alpha_;
};

#pragma GCC diagnostic pop

enum class KernelType { renormalisedGaussian, wendlandC2 };

inline std::vector<std::string> kernelNames() {
    return {RenormalisedGaussian::name, WendlandC2::name};
}

} // namespace wcsph::kernels
