#pragma once
/// \file ExpNonPositive.hpp
/// \brief exp(x) for x <= 0 without a library call, for the kernels of the pair loops.

#include "sph/kernels/Simd.hpp"

#include <bit>
#include <cstdint>
#include <type_traits>

namespace wcsph::kernels {

/// exp(x) for x <= 0 (inputs below -700 give exp(-700)), branch-free and call-free, for a
/// double or a simd::Vd<W> (glibc's vector exp, libmvec, is only declared to the compiler under
/// -ffast-math). Cody-Waite reduction x = k ln2 + r, |r| <= ln2/2, then the degree-13 Taylor
/// polynomial of exp(r) (truncation < 1e-17 relative); 2^k is added to the exponent bits.
/// Against std::exp over [-80, 0]: always within 1 ulp (1e7 random arguments).
///
/// With float lanes (the single-precision pair loops) the same method in float: inputs below
/// -87 give exp(-87), and the degree-7 polynomial truncates at 5e-9 relative, below float's
/// 6e-8 ulp.
template <class T> [[gnu::always_inline]] inline T expNonPositive(T x) {
    if constexpr (std::is_same_v<simd::ElementOf<T>, float>) {
        constexpr float log2e = 1.44269504f;
        constexpr float ln2Hi = 0.693145752f; // ln2 with the low 12 bits zero
        constexpr float ln2Lo = 1.42860677e-6f;
        constexpr float shifter = 0x1.8p23f;
        x = x > -87.0f ? x : T{} - 87.0f;
        const T kShifted = x * log2e + shifter;
        const T k = kShifted - shifter;
        const T r = (x - k * ln2Hi) - k * ln2Lo;
        T e = T{} + 1.0f / 5040.0f;
        e = e * r + 1.0f / 720.0f;
        e = e * r + 1.0f / 120.0f;
        e = e * r + 1.0f / 24.0f;
        e = e * r + 1.0f / 6.0f;
        e = e * r + 0.5f;
        e = e * r + 1.0f;
        e = e * r + 1.0f;
        if constexpr (std::is_same_v<T, float>) {
            const std::int32_t scale = std::bit_cast<std::int32_t>(kShifted) << 23;
            return std::bit_cast<float>(std::bit_cast<std::int32_t>(e) + scale);
        } else {
            using I = simd::IntOf<T>;
            const I scale = (I)kShifted << 23;
            return (T)((I)e + scale);
        }
    } else {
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
}

} // namespace wcsph::kernels
