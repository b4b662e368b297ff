#pragma once
/// \file Candidates.hpp
/// \brief The neighbour candidates of one point: the three contiguous row ranges of its
/// 3 x 3 cells (CellList::rowRanges), W at a time, with the support mask (Cabana's
/// neighbor_parallel_for idea: the loop is the library's, the caller writes only the pair).
///
/// forEachCandidate<T, skipSelf>(cells, point, positions, s2, pair) calls
///   pair(j, rx, ry, r2, in)
/// with rIJ = point - r_j (T: double, simd::Vd<W> or simd::Vf<W>; with float lanes rIJ is
/// taken in double and rounded), r2 = |rIJ|^2 and 'in' the mask of the
/// candidates within the support (r2 < s2; and r2 > 0 when skipSelf). With T = double the
/// loop branches on the support and passes simd::AllLanes: the branchy scalar loop for CPUs
/// without AVX2. With a vector T the loop is branch-free: lanes past the end of a range
/// read the next particles or the padding of PairArrays, and are masked out. Lane l of a
/// range takes j = b + l, b + l + W, ...; the caller sums its lanes in a fixed order at the
/// end, so results depend on the data only (not on threads or alignment). Returns the count
/// of candidates within the support (the interactions).

#include "core/Types.hpp"
#include "particles/CellList.hpp"
#include "sph/kernels/Simd.hpp"

#include <cstdint>
#include <type_traits>

namespace wcsph::sph {

/// Positions as two flat arrays (PairArrays x, y; padded for the vector loads).
template <class E> struct FlatPositions {
    const E* x;
    const E* y;
    template <class T> [[gnu::always_inline]] T xs(std::uint32_t j) const {
        return kernels::simd::load<T>(x + j);
    }
    template <class T> [[gnu::always_inline]] T ys(std::uint32_t j) const {
        return kernels::simd::load<T>(y + j);
    }
    /// xi - x_j and yi - y_j for the lanes from j on, taken in E and rounded to T's element
    /// (float lanes: the relative position, not the absolute one, is what float holds).
    template <class T> [[gnu::always_inline]] T relX(E xi, std::uint32_t j) const {
        return kernels::simd::differenceFrom<T>(xi, x + j);
    }
    template <class T> [[gnu::always_inline]] T relY(E yi, std::uint32_t j) const {
        return kernels::simd::differenceFrom<T>(yi, y + j);
    }
};

/// Positions as the ParticleSet's 2-vectors: the scalar loop only.
struct PointPositions {
    const Vector2* r;
    template <class T> [[gnu::always_inline]] T xs(std::uint32_t j) const { return r[j].x(); }
    template <class T> [[gnu::always_inline]] T ys(std::uint32_t j) const { return r[j].y(); }
};

/// The candidate ranges as the cell list gives them (indices into the particle arrays).
struct AllParticles {
    [[gnu::always_inline]] std::uint32_t operator()(std::uint32_t i) const { return i; }
};
/// The ranges of the non-wall particles alone, in arrays that hold only them in the same
/// order (PairArrays::nonWall): before[i] = how many non-wall particles precede particle i,
/// so a range [b, e) of the cell list becomes [before[b], before[e]).
struct NonWallParticles {
    const std::uint32_t* before;
    [[gnu::always_inline]] std::uint32_t operator()(std::uint32_t i) const { return before[i]; }
};

template <class T, bool skipSelf, class Positions, class Pair, class Ranges = AllParticles>
[[gnu::always_inline]] inline std::uint64_t
forEachCandidate(const CellList& cells, const Vector2& point, double xi, double yi,
                 const Positions& pos, kernels::simd::ElementOf<T> s2, Pair&& pair,
                 const Ranges& ranges = {}) {
    namespace simd = kernels::simd;
    std::uint32_t rb[3], re[3];
    cells.rowRanges(point, rb, re);
    for (int row = 0; row < 3; ++row) {
        rb[row] = ranges(rb[row]);
        re[row] = ranges(re[row]);
    }
    if constexpr (std::is_arithmetic_v<T>) {
        std::uint64_t count = 0;
        for (int row = 0; row < 3; ++row) {
            for (std::uint32_t j = rb[row]; j < re[row]; ++j) {
                const T rx = xi - pos.template xs<T>(j);
                const T ry = yi - pos.template ys<T>(j);
                const T r2 = rx * rx + ry * ry;
                if (!(r2 < s2 && (!skipSelf || r2 > 0.0))) {
                    continue;
                }
                pair(j, rx, ry, r2, simd::AllLanes{});
                ++count;
            }
        }
        return count;
    } else {
        using I = simd::IntOf<T>;
        using E = simd::ElementOf<T>;
        constexpr int W = simd::lanes<T>;
        const T lane = simd::laneNumbers<T>();
        I vCount{};
        for (int row = 0; row < 3; ++row) {
            const std::uint32_t b = rb[row], e = re[row];
            for (std::uint32_t j = b; j < e; j += W) {
                const I valid = lane < static_cast<E>(e - j);
                const T rx = pos.template relX<T>(xi, j);
                const T ry = pos.template relY<T>(yi, j);
                const T r2 = rx * rx + ry * ry;
                I in;
                if constexpr (skipSelf) {
                    in = (r2 < s2) & (r2 > E(0)) & valid;
                } else {
                    in = (r2 < s2) & valid;
                }
                pair(j, rx, ry, r2, in);
                vCount -= in; // a true lane is -1
            }
        }
        return static_cast<std::uint64_t>(simd::sum(vCount));
    }
}

} // namespace wcsph::sph
