#pragma once
/// \file ParticleShifting.hpp
/// \brief Particle shifting as two bodies of sph::NeighbourLoop (sph/physics/ShiftingPair.hpp):
/// the sums of every fluid particle over its neighbour candidates (at this machine's
/// instruction set, like the force loop), then its shift, tangential only within the surface
/// band. Each writes its own entries only (gather form).

#include "particles/CellList.hpp"
#include "particles/ParticleSet.hpp"
#include "sph/neighbours/Candidates.hpp"
#include "sph/neighbours/NeighbourLoop.hpp"
#include "sph/physics/FluidPair.hpp" // floatCut
#include "sph/physics/ShiftingPair.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>
#include <type_traits>

namespace wcsph::solvers {

/// The lanes of the shifting loops at the machine's width W (sph::NeighbourLoop): 8 floats
/// on AVX2 with pairPrecision single (as the force loop), else W doubles (1: the scalar loop).
template <bool single, int W>
using ShiftingLanes = std::conditional_t<single && W == 4, kernels::simd::Vf<8>,
                                         std::conditional_t<W == 1, double, kernels::simd::Vd<W>>>;

/// A subset of the particles, compacted in index order: their positions (padded for the
/// vector loads) and, through before[i] (the members before index i, n + 1 entries), the
/// members of any cell-list range [b, e) as the contiguous range [before[b], before[e]).
/// The wall particles for the wall distances, the shifted ones for the divergence.
struct CompactSubset {
    static constexpr std::size_t padding = 8;
    std::vector<std::uint32_t> before;
    std::vector<std::uint32_t> index; ///< the members' particle indices, ascending
    std::vector<double> x, y;         ///< their positions [m], padded with zeros

    template <class Member> void build(const PairArrays& a, std::size_t n, Member&& member) {
        before.resize(n + 1);
        index.clear();
        before[0] = 0;
        for (std::size_t i = 0; i < n; ++i) {
            if (member(i)) {
                index.push_back(static_cast<std::uint32_t>(i));
            }
            before[i + 1] = static_cast<std::uint32_t>(index.size());
        }
        x.assign(index.size() + padding, 0.0);
        y.assign(index.size() + padding, 0.0);
        for (std::size_t k = 0; k < index.size(); ++k) {
            x[k] = a.x[index[k]];
            y[k] = a.y[index[k]];
        }
    }
};

/// The squared distance from particle i to the nearest wall particle in the cell rows of its
/// support (+infinity when they hold none), over the compacted wall particles of those rows
/// only. T: double or a vector of doubles; the minimum is exact either way.
template <class T>
[[gnu::always_inline]] inline double nearestWall2(const PairArrays& a, const CellList& cells,
                                                  const CompactSubset& walls, std::ptrdiff_t i) {
    namespace simd = kernels::simd;
    constexpr double inf = std::numeric_limits<double>::infinity();
    const double xi = a.x[i], yi = a.y[i];
    std::uint32_t rb[3], re[3];
    cells.rowRanges(Vector2(xi, yi), rb, re);
    T best = T{} + inf;
    for (int row = 0; row < 3; ++row) {
        const std::uint32_t b = walls.before[rb[row]], e = walls.before[re[row]];
        if constexpr (std::is_arithmetic_v<T>) {
            for (std::uint32_t k = b; k < e; ++k) {
                const double rx = xi - walls.x[k], ry = yi - walls.y[k];
                best = std::min(best, rx * rx + ry * ry);
            }
        } else {
            constexpr int W = simd::lanes<T>;
            const T lane = simd::laneNumbers<T>();
            for (std::uint32_t k = b; k < e; k += W) {
                const auto valid = lane < static_cast<double>(e - k);
                const T rx = xi - simd::load<T>(walls.x.data() + k);
                const T ry = yi - simd::load<T>(walls.y.data() + k);
                const T r2 = rx * rx + ry * ry;
                best = valid & (r2 < best) ? r2 : best;
            }
        }
    }
    return simd::foldLanes(best, [](double p, double q) { return p < q ? p : q; });
}

/// Pass 0 (with a wall band): every fluid particle's squared distance to its nearest wall
/// particle (nearestWall2; +infinity for the others), which pass 1 and pass 2 read.
struct WallDistances {
    using Result = sph::NoResult;
    static constexpr bool hasScalar = true;
    static constexpr std::ptrdiff_t blockSize = 128;

    const PairArrays& a;
    const CellList& cells;
    const ParticleKind* kind;
    const CompactSubset& walls; ///< the wall particles
    Scalar* wallDistance2;      ///< out [m2]

    template <int W>
    [[gnu::always_inline]] void run(std::ptrdiff_t i0, std::ptrdiff_t i1, sph::NoResult&) const {
        using T = std::conditional_t<W == 1, double, kernels::simd::Vd<W>>;
        for (std::ptrdiff_t i = i0; i < i1; ++i) {
            wallDistance2[i] = kind[i] == ParticleKind::fluid
                                   ? nearestWall2<T>(a, cells, walls, i)
                                   : std::numeric_limits<double>::infinity();
        }
    }
};

/// The particles of a wall band whose sums pass 2 reads: the band itself, and the particles
/// within the surface band of a band particle (nearSurface reads their kernel sum). The rest
/// of the water gets no sums.
struct BandReach {
    const PairArrays& a;
    const CellList& cells;
    const ParticleKind* kind;
    const Scalar* wallDistance2; ///< pass 0's
    const std::uint32_t* bandBefore; ///< band particles before each index
    Scalar wallBand2;    ///< (wallBand dx)^2
    Scalar reach2;       ///< ((wallBand + surfaceBand) dx)^2 with a margin: a bound
    Scalar surfaceBand2; ///< (surfaceBand dx)^2

    bool inBand(std::size_t j) const { return wallDistance2[j] < wallBand2; }

    bool operator()(std::ptrdiff_t i) const {
        if (inBand(static_cast<std::size_t>(i))) {
            return true;
        }
        if (!(wallDistance2[i] < reach2)) { // farther than any band particle's surface band
            return false;
        }
        const double xi = a.x[i], yi = a.y[i];
        std::uint32_t rb[3], re[3];
        cells.rowRanges(Vector2(xi, yi), rb, re);
        for (int row = 0; row < 3; ++row) {
            if (bandBefore[re[row]] == bandBefore[rb[row]]) {
                continue;
            }
            for (std::uint32_t j = rb[row]; j < re[row]; ++j) {
                if (kind[j] != ParticleKind::fluid || !inBand(j)) {
                    continue;
                }
                // j's nearSurface tests xj - xi: the same square, the negation is exact
                const double rx = a.x[j] - xi, ry = a.y[j] - yi;
                if (rx * rx + ry * ry < surfaceBand2) {
                    return true;
                }
            }
        }
        return false;
    }
};

/// Pass 1: the sums of every fluid particle over its neighbour candidates; 'gamma' holds the
/// whole kernel sum (the particle's own W(0) V_i included). Other particles get gamma = 1:
/// they never count as surface particles.
/// single (sphSchemes pairPrecision single, AVX2): 8 float lanes as the force loop (the
/// relative positions rounded once from double, PairArrays' float volumes, float kernel and
/// terms; the lanes added in double). The shift is at most 0.1 dx a step and the surface
/// test compares gamma with 0.9: float's 6e-8 of the sums changes neither measurably
/// (doc/performance.md, "Float shifting loops").
template <class Kernel, bool single = false> struct ParticleShifting {
    using Result = sph::NoResult;
    static constexpr bool hasScalar = true;
    static constexpr std::ptrdiff_t blockSize = 128;

    const PairArrays& a; ///< the state after the corrector (positions, V = m/rho)
    const CellList& cells;
    const ParticleKind* kind;
    Kernel K;
    Scalar R;        ///< anti-clumping coefficient
    Scalar invWdx;   ///< 1 / W(dx)
    sph::ShiftingSums<Scalar>* sums; ///< out
    /// With a wall band whose reach lies within the support (else null: every fluid
    /// particle gets sums): which particles pass 2 reads; the others get gamma = 1.
    const BandReach* reach = nullptr;

    template <int W>
    [[gnu::always_inline]] void run(std::ptrdiff_t i0, std::ptrdiff_t i1, sph::NoResult& r) const {
        runLanes<ShiftingLanes<single, W>>(i0, i1, r);
    }

    template <class T>
    [[gnu::always_inline]] void runLanes(std::ptrdiff_t i0, std::ptrdiff_t i1, sph::NoResult&) const {
        namespace simd = kernels::simd;
        using E = simd::ElementOf<T>;
        constexpr bool f32 = std::is_same_v<E, float>;
        const Kernel Kl = K; // a local copy: its constants stay in registers
        const sph::FlatPositions<double> pos{a.x.data(), a.y.data()};
        const E* V;
        E s2;
        if constexpr (f32) {
            V = a.fvol.data();
            s2 = sph::floatCut(Kl.support2());
        } else {
            V = a.vol.data();
            s2 = Kl.support2();
        }
        const E Rl = static_cast<E>(R), invWdxl = static_cast<E>(invWdx);
        const Scalar selfW0 = Kl.W(0.0);
        for (std::ptrdiff_t i = i0; i < i1; ++i) {
            if (kind[i] != ParticleKind::fluid) {
                sums[i] = sph::ShiftingSums<Scalar>{};
                sums[i].gamma = 1;
                continue;
            }
            if (reach != nullptr && !(*reach)(i)) {
                sums[i] = sph::ShiftingSums<Scalar>{};
                sums[i].gamma = 1;
                continue;
            }
            const double xi = a.x[i], yi = a.y[i];
            if (reach != nullptr && !reach->inBand(static_cast<std::size_t>(i))) {
                // Reached but not in the band: pass 2 reads its kernel sum alone (is it a
                // surface particle?), so W alone: the same terms as the full sums' gamma,
                // in the same order, so the same bits.
                T g{};
                sph::forEachCandidate<T, true>(
                    cells, Vector2(xi, yi), xi, yi, pos, s2,
                    [&](std::uint32_t j, T, T, T r2, auto in) __attribute__((always_inline)) {
                        g += simd::keep(Kl.WIn(r2) * simd::load<T>(V + j), in);
                    });
                sums[i] = sph::ShiftingSums<Scalar>{};
                if constexpr (f32) {
                    sums[i].gamma = simd::sumDouble(g);
                } else {
                    sums[i].gamma = simd::sum(g);
                }
                sums[i].gamma += selfW0 * a.vol[i];
                continue;
            }
            sph::ShiftingSums<T> s;
            sph::forEachCandidate<T, true>(
                cells, Vector2(xi, yi), xi, yi, pos, s2,
                [&](std::uint32_t j, T rx, T ry, T r2, auto in) __attribute__((always_inline)) {
                    const T Vj = simd::load<T>(V + j);
                    T Wk, Fk;
                    Kl.WFIn(r2, Wk, Fk);
                    const T WV = simd::keep(Wk * Vj, in);
                    const T FV = simd::keep(Fk * Vj, in);
                    const T q = simd::keep(Wk * invWdxl, in);
                    sph::shiftingPair(rx, ry, WV, FV, q, Rl, s);
                });
            if constexpr (f32) {
                sums[i] = sph::laneSumsDouble(s);
            } else {
                sums[i] = sph::laneSums(s);
            }
            sums[i].gamma += selfW0 * a.vol[i];
        }
    }
};

/// Pass 2: the shift of every fluid particle from its sums, with only the tangential part
/// kept on the surface and within the surface band (a surface particle, kernel sum below
/// nearSurface, closer than 'band'). A scalar distance scan that stops at the first surface
/// particle: it reads no kernel, so the plain loop is as fast as a vector one.
struct SurfaceBandShift {
    using Result = sph::NoResult;
    static constexpr bool hasScalar = true;
    static constexpr std::ptrdiff_t blockSize = 128;

    const PairArrays& a;
    const CellList& cells;
    const ParticleKind* kind;
    const sph::ShiftingSums<Scalar>* sums;
    sph::ShiftingParams p;
    Scalar D;        ///< C Ma (2h)^2 [m2]
    Scalar maxShift; ///< [m]
    Scalar band2;    ///< (surfaceBand dx)^2 [m2]
    Vector2* shift;  ///< out
    Scalar wallBand2 = 0; ///< (wallBand dx)^2 [m2]; 0: every fluid particle shifts
    const Scalar* wallDistance2 = nullptr; ///< with wallBand2 > 0: pass 1's nearestWall2

    template <int W>
    [[gnu::always_inline]] void run(std::ptrdiff_t i0, std::ptrdiff_t i1, sph::NoResult&) const {
        for (std::ptrdiff_t i = i0; i < i1; ++i) {
            if (kind[i] != ParticleKind::fluid || (wallBand2 > 0 && !nearWall(i))) {
                shift[i].setZero();
                continue;
            }
            const Scalar gamma = sums[i].gamma;
            const bool inside = gamma >= p.nearSurface; // not a surface particle itself
            shift[i] = sph::shiftFrom(sums[i], D, 0.0, maxShift, p, inside && nearSurface(i));
        }
    }

    /// A wall particle closer than the wall band (within the cell rows of the support).
    bool nearWall(std::ptrdiff_t i) const { return wallDistance2[i] < wallBand2; }

    bool nearSurface(std::ptrdiff_t i) const {
        const double xi = a.x[i], yi = a.y[i];
        std::uint32_t rb[3], re[3];
        cells.rowRanges(Vector2(xi, yi), rb, re);
        for (int row = 0; row < 3; ++row) {
            for (std::uint32_t j = rb[row]; j < re[row]; ++j) {
                if (kind[j] != ParticleKind::fluid || sums[j].gamma >= p.nearSurface) {
                    continue;
                }
                const double rx = xi - a.x[j], ry = yi - a.y[j];
                if (rx * rx + ry * ry < band2) {
                    return true;
                }
            }
        }
        return false;
    }
};

/// Pass 3 (shifting { correctDensity yes; }): the divergence of the shift field at every
/// fluid particle, div_i = SUM_j (dr_j - dr_i) . grad_i W_ij V_j, so that its density can
/// follow the volume the shift gives it, rho_i (1 - div_i). Shifting moves particles but
/// not their mass or density: where it spreads them (the rows under the free surface, the
/// bed row pushed off the ghosts) the water would stand taller at the same mass and
/// pressure, and the tailwater of the full jump rose by 4 % (doc/validation.md). The
/// difference form is zero for a uniform shift, so moving a block of water rigidly changes
/// no density. The wall ghosts count, as water that does not shift: a particle shifted onto
/// the ghost lattice is compressed and pushed back. (Left out, as the mirror of the water,
/// a Fr1 = 3 jump put a particle through the bed at 0.22 s.)
/// dx, dy: the shift in two padded arrays (the vector loads read past a range); single: the
/// vector loop in 8 float lanes (dxf, dyf: the shift rounded to float), as ParticleShifting.
template <class Kernel, bool single = false> struct ShiftDivergence {
    using Result = sph::NoResult;
    static constexpr bool hasScalar = true;
    static constexpr std::ptrdiff_t blockSize = 128;

    const PairArrays& a; ///< the state the shifts were computed from
    const CellList& cells;
    const ParticleKind* kind;
    Kernel K;
    const double* dx; ///< shift x of every particle, padded [m]
    const double* dy; ///< shift y [m]
    Scalar maxDiv;    ///< |div_i| is clamped to this (ShiftingParams::maxVolumeChange)
    Scalar* div;      ///< out: div_i (dimensionless), 0 for all but fluid particles
    /// The particles with a non-zero shift (CompactSubset::build).
    const CompactSubset& shifted;
    const float* dxf = nullptr; ///< with single: dx and dy in float, padded
    const float* dyf = nullptr;
    /// With single: the shift and the float volume of the shifted particles, in the order
    /// of 'shifted' (padded), for the vector form of stillDivergence.
    const float* shiftedDx = nullptr;
    const float* shiftedDy = nullptr;
    const float* shiftedV = nullptr;

    template <int W>
    [[gnu::always_inline]] void run(std::ptrdiff_t i0, std::ptrdiff_t i1, sph::NoResult& r) const {
        runLanes<ShiftingLanes<single, W>>(i0, i1, r);
    }

    template <class T>
    [[gnu::always_inline]] void runLanes(std::ptrdiff_t i0, std::ptrdiff_t i1, sph::NoResult&) const {
        namespace simd = kernels::simd;
        using E = simd::ElementOf<T>;
        constexpr bool f32 = std::is_same_v<E, float>;
        const Kernel Kl = K;
        const sph::FlatPositions<double> pos{a.x.data(), a.y.data()};
        const E* V;
        const E* sx;
        const E* sy;
        E s2;
        if constexpr (f32) {
            V = a.fvol.data();
            sx = dxf;
            sy = dyf;
            s2 = sph::floatCut(Kl.support2());
        } else {
            V = a.vol.data();
            sx = dx;
            sy = dy;
            s2 = Kl.support2();
        }
        for (std::ptrdiff_t i = i0; i < i1; ++i) {
            if (kind[i] != ParticleKind::fluid) {
                div[i] = 0;
                continue;
            }
            const double xi = a.x[i], yi = a.y[i];
            // A particle that does not shift, among neighbours that do not either, keeps
            // its volume: every term is (0 - 0) . grad W = +-0. With a wall band that is
            // most of the water, so the rows and then the vectors of candidates that hold
            // no shift are skipped; the result is the same but for the sign of a zero,
            // which rho (1 - div) does not see.
            if (dx[i] == 0 && dy[i] == 0) {
                if constexpr (f32) {
                    div[i] = std::clamp(stillDivergenceLanes<T>(Kl, xi, yi), -maxDiv, maxDiv);
                } else {
                    div[i] = std::clamp(stillDivergence(Kl, xi, yi), -maxDiv, maxDiv);
                }
                continue;
            }
            const T dxi = T{} + sx[i], dyi = T{} + sy[i];
            T s{};
            sph::forEachCandidate<T, true>(
                cells, Vector2(xi, yi), xi, yi, pos, s2,
                [&](std::uint32_t j, T rx, T ry, T r2, auto in) __attribute__((always_inline)) {
                    const T FV = simd::keep(Kl.FIn(r2) * simd::load<T>(V + j), in);
                    const T ddx = simd::load<T>(sx + j) - dxi;
                    const T ddy = simd::load<T>(sy + j) - dyi;
                    s += (ddx * rx + ddy * ry) * FV;
                });
            if constexpr (f32) {
                div[i] = std::clamp(simd::sumDouble(s), -maxDiv, maxDiv);
            } else {
                div[i] = std::clamp(simd::sum(s), -maxDiv, maxDiv);
            }
        }
    }

    /// stillDivergence in float lanes over the compacted shifted particles of the rows (the
    /// float path): each row's members are contiguous in 'shifted', so the lanes read them
    /// with plain loads. The lanes are added in double in a fixed order.
    template <class T>
    [[gnu::always_inline]] double stillDivergenceLanes(const Kernel& Kl, double xi, double yi) const {
        namespace simd = kernels::simd;
        using E = simd::ElementOf<T>;
        using I = simd::IntOf<T>;
        constexpr int W = simd::lanes<T>;
        std::uint32_t rb[3], re[3];
        cells.rowRanges(Vector2(xi, yi), rb, re);
        const E s2 = sph::floatCut(Kl.support2());
        const T lane = simd::laneNumbers<T>();
        T s{};
        for (int row = 0; row < 3; ++row) {
            const std::uint32_t b = shifted.before[rb[row]], e = shifted.before[re[row]];
            for (std::uint32_t k = b; k < e; k += W) {
                const I valid = lane < static_cast<E>(e - k);
                const T rx = simd::differenceFrom<T>(xi, shifted.x.data() + k);
                const T ry = simd::differenceFrom<T>(yi, shifted.y.data() + k);
                const T r2 = rx * rx + ry * ry;
                const I in = (r2 < s2) & (r2 > E(0)) & valid;
                const T FV = simd::keep(Kl.FIn(r2) * simd::load<T>(shiftedV + k), in);
                s += (simd::load<T>(shiftedDx + k) * rx + simd::load<T>(shiftedDy + k) * ry) * FV;
            }
        }
        return simd::sumDouble(s);
    }

    /// div_i of a particle that does not shift: only its shifted neighbours give terms
    /// (dr_j . grad_i W_ij V_j), so a scalar loop over the shifted particles of its rows
    /// (in index order) replaces the vector loop over every candidate. With a wall band that
    /// is most of the water.
    double stillDivergence(const Kernel& Kl, double xi, double yi) const {
        std::uint32_t rb[3], re[3];
        cells.rowRanges(Vector2(xi, yi), rb, re);
        const double s2 = Kl.support2();
        double s = 0;
        for (int row = 0; row < 3; ++row) {
            for (std::uint32_t k = shifted.before[rb[row]]; k < shifted.before[re[row]]; ++k) {
                const double rx = xi - shifted.x[k], ry = yi - shifted.y[k];
                const double r2 = rx * rx + ry * ry;
                if (r2 < s2 && r2 > 0) {
                    const std::uint32_t j = shifted.index[k];
                    s += (dx[j] * rx + dy[j] * ry) * (Kl.FIn(r2) * a.vol[j]);
                }
            }
        }
        return s;
    }
};

} // namespace wcsph::solvers
