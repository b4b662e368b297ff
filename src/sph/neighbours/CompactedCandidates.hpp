#pragma once
/// \file CompactedCandidates.hpp
/// \brief The float pair loops in two passes: first the candidates of a point are tested
/// against the support and the ones inside are packed to the front of small buffers
/// (their relative position, r^2 and the fields the pair needs), then the pair runs on the
/// packed buffers, 8 true neighbours per vector.
///
/// Why: the candidate ranges of forEachCandidate (Candidates.hpp) are the three rows of
/// 3 x 3 cells, about 2.5 candidates per neighbour inside the support (115 lanes for 46
/// neighbours with the Gaussian at h = 4/3 dx), and the masked loop evaluates the kernel and
/// the whole pair on every lane. Packing costs a compare, a lane permutation and a store per
/// field and vector of candidates; the kernel (a float exp) and the pair terms then run on
/// full vectors only.
///
/// The packing uses AVX2 (vmovmskps, vpermps): everything here is compiled for
/// x86-64-v3 and must only be called from code that runs on such a CPU (the AVX2 block of
/// SimdDispatch.hpp). WCSPH_COMPACTED_LOOPS says whether it exists on this platform.
///
/// Order: the packed neighbours keep the candidates' order (rows, then j), and lane l of
/// the pair vectors takes packed entries l, l + 8, ...; the caller sums its lanes in a fixed
/// order, so results depend on the data only, not on threads or alignment. The result is
/// not bitwise that of the masked loop (the lanes hold other neighbours, so the float sums
/// round differently); it is the same sum to float round-off.

#include "core/Types.hpp"
#include "particles/CellList.hpp"
#include "sph/kernels/Simd.hpp"
#include "sph/neighbours/Candidates.hpp"

#include <cstdint>

#if defined(__GNUC__) && defined(__x86_64__)
#define WCSPH_COMPACTED_LOOPS 1
#include <immintrin.h>
#else
#define WCSPH_COMPACTED_LOOPS 0
#endif

#if WCSPH_COMPACTED_LOOPS

// The vector types are only ever used inside inline functions: no ABI crosses a call.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"

namespace wcsph::sph {

/// For each 8-bit lane mask, the numbers of its set lanes first, 3 bits each (lane k of the
/// packed vector takes source lane (code >> 3k) & 7): 1 KiB, where a table of 8-int
/// vectors would take 8 KiB of the L1 cache that the pair loop's data needs.
struct LeftPackCodes {
    std::uint32_t code[256];
};
inline constexpr LeftPackCodes leftPackCodes = [] {
    LeftPackCodes t{};
    for (unsigned m = 0; m < 256; ++m) {
        std::uint32_t c = 0;
        unsigned k = 0;
        for (unsigned lane = 0; lane < 8; ++lane) {
            if ((m >> lane) & 1U) {
                c |= lane << (3 * k);
                ++k;
            }
        }
        t.code[m] = c;
    }
    return t;
}();

/// Buffers of the packed neighbours of one point: their relative position and r^2, and NF
/// fields. Filled to 'capacity' before the pair pass runs on them (a point with more
/// neighbours, e.g. water compressed at an impact, runs the pair pass more than once).
template <int NF> struct CompactedNeighbours {
    static constexpr int capacity = 256;
    static constexpr int stride = capacity + 8; // room for a vector stored at the last entry
    alignas(32) float rx[stride];
    alignas(32) float ry[stride];
    alignas(32) float r2[stride];
    alignas(32) float field[NF][stride];
};

namespace compacted {

using Vf8 = kernels::simd::Vf<8>;
using Vi8 = kernels::simd::IntOf<Vf8>;

[[gnu::always_inline, gnu::target("arch=x86-64-v3")]] inline void store(float* to, Vf8 v) {
    __builtin_memcpy(to, &v, sizeof(v));
}
[[gnu::always_inline, gnu::target("arch=x86-64-v3")]] inline Vf8 permute(Vf8 v, __m256i p) {
    return (Vf8)_mm256_permutevar8x32_ps((__m256)v, p);
}

/// The pair pass over the packed entries [0, n): lanes past n hold zeros (r^2 = 0 and every
/// field 0) and are masked out.
template <int NF, class Pair>
[[gnu::always_inline, gnu::target("arch=x86-64-v3")]] inline void
pairPass(CompactedNeighbours<NF>& buf, int n, Pair& pair) {
    namespace simd = kernels::simd;
    const Vf8 zero{};
    store(buf.rx + n, zero);
    store(buf.ry + n, zero);
    store(buf.r2 + n, zero);
    for (int f = 0; f < NF; ++f) {
        store(buf.field[f] + n, zero);
    }
    const Vf8 lane = simd::laneNumbers<Vf8>();
    for (int k = 0; k < n; k += 8) {
        const Vi8 in = lane < static_cast<float>(n - k);
        Vf8 fields[NF];
        for (int f = 0; f < NF; ++f) {
            fields[f] = simd::load<Vf8>(buf.field[f] + k);
        }
        pair(simd::load<Vf8>(buf.rx + k), simd::load<Vf8>(buf.ry + k),
             simd::load<Vf8>(buf.r2 + k), fields, in);
    }
}

} // namespace compacted

/// forEachCandidate's float loop in two passes (see the file comment): for each candidate j
/// of 'point' (the cell list's three row ranges, mapped by 'ranges') with r^2 < s2 (and
/// r^2 > 0 when skipSelf), the relative position xi - x_j (taken in double, rounded once),
/// r^2 and fields[f][j] are packed into 'buf'; then
///   pair(rx, ry, r2, const Vf8 (&fields)[NF], in)
/// runs on 8 packed neighbours at a time ('in': the lanes that hold one). Returns the number
/// of neighbours (the interactions). The field arrays and the positions must be readable 7
/// entries past every range (PairArrays' padding).
template <int NF, bool skipSelf, class Pair, class Ranges = AllParticles>
[[gnu::always_inline, gnu::target("arch=x86-64-v3")]] inline std::uint64_t
forEachNeighbourCompacted(const CellList& cells, const Vector2& point, double xi, double yi,
                          const FlatPositions<double>& pos, float s2,
                          const float* const (&fields)[NF], CompactedNeighbours<NF>& buf,
                          Pair&& pair, const Ranges& ranges = {}) {
    namespace simd = kernels::simd;
    using compacted::Vf8;
    using compacted::Vi8;
    std::uint32_t rb[3], re[3];
    cells.rowRanges(point, rb, re);
    const Vf8 lane = simd::laneNumbers<Vf8>();
    const __m256i shifts = _mm256_setr_epi32(0, 3, 6, 9, 12, 15, 18, 21);
    const __m256i seven = _mm256_set1_epi32(7);
    std::uint64_t total = 0;
    int n = 0;
    for (int row = 0; row < 3; ++row) {
        const std::uint32_t b = ranges(rb[row]), e = ranges(re[row]);
        for (std::uint32_t j = b; j < e; j += 8) {
            const Vi8 valid = lane < static_cast<float>(e - j);
            const Vf8 rx = pos.template relX<Vf8>(xi, j);
            const Vf8 ry = pos.template relY<Vf8>(yi, j);
            const Vf8 r2 = rx * rx + ry * ry;
            Vi8 in;
            if constexpr (skipSelf) {
                in = (r2 < s2) & (r2 > 0.0f) & valid;
            } else {
                in = (r2 < s2) & valid;
            }
            const int mask = _mm256_movemask_ps((__m256)in);
            // Branch-free: every vector is stored, the cursor moves by the lanes kept.
            const __m256i perm = _mm256_and_si256(
                _mm256_srlv_epi32(_mm256_set1_epi32(static_cast<int>(leftPackCodes.code[mask])),
                                  shifts),
                seven);
            compacted::store(buf.rx + n, compacted::permute(rx, perm));
            compacted::store(buf.ry + n, compacted::permute(ry, perm));
            compacted::store(buf.r2 + n, compacted::permute(r2, perm));
            for (int f = 0; f < NF; ++f) {
                compacted::store(buf.field[f] + n,
                                 compacted::permute(simd::load<Vf8>(fields[f] + j), perm));
            }
            n += __builtin_popcount(static_cast<unsigned>(mask));
            if (n > CompactedNeighbours<NF>::capacity - 8) {
                compacted::pairPass(buf, n, pair);
                total += static_cast<std::uint64_t>(n);
                n = 0;
            }
        }
    }
    if (n > 0) {
        compacted::pairPass(buf, n, pair);
        total += static_cast<std::uint64_t>(n);
    }
    return total;
}

} // namespace wcsph::sph

#pragma GCC diagnostic pop

#endif // WCSPH_COMPACTED_LOOPS
