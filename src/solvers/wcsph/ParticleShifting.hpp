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
#include "sph/physics/ShiftingPair.hpp"

#include <algorithm>
#include <cstdint>
#include <type_traits>

namespace wcsph::solvers {

/// Whether a wall particle lies closer than sqrt(r2) to particle i (r2 at most the support's
/// square: the scan covers the cell rows of the support only).
inline bool wallWithin(const PairArrays& a, const CellList& cells, const ParticleKind* kind,
                       std::ptrdiff_t i, Scalar r2) {
    const double xi = a.x[i], yi = a.y[i];
    std::uint32_t rb[3], re[3];
    cells.rowRanges(Vector2(xi, yi), rb, re);
    for (int row = 0; row < 3; ++row) {
        for (std::uint32_t j = rb[row]; j < re[row]; ++j) {
            if (kind[j] != ParticleKind::wall) {
                continue;
            }
            const double rx = xi - a.x[j], ry = yi - a.y[j];
            if (rx * rx + ry * ry < r2) {
                return true;
            }
        }
    }
    return false;
}

/// Pass 1: the sums of every fluid particle over its neighbour candidates; 'gamma' holds the
/// whole kernel sum (the particle's own W(0) V_i included). Other particles get gamma = 1:
/// they never count as surface particles.
template <class Kernel> struct ParticleShifting {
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
    /// > 0: only particles with a wall closer than sqrt(sumBand2) get sums (the wall band
    /// plus the surface band: what pass 2 reads); the others get gamma = 1. 0: all.
    Scalar sumBand2 = 0;

    template <int W>
    [[gnu::always_inline]] void run(std::ptrdiff_t i0, std::ptrdiff_t i1, sph::NoResult&) const {
        using T = std::conditional_t<W == 1, double, kernels::simd::Vd<W>>;
        namespace simd = kernels::simd;
        const Kernel Kl = K; // a local copy: its constants stay in registers
        const sph::FlatPositions<double> pos{a.x.data(), a.y.data()};
        const double* V = a.vol.data();
        const Scalar selfW0 = Kl.W(0.0);
        for (std::ptrdiff_t i = i0; i < i1; ++i) {
            if (kind[i] != ParticleKind::fluid ||
                (sumBand2 > 0 && !wallWithin(a, cells, kind, i, sumBand2))) {
                sums[i] = sph::ShiftingSums<Scalar>{};
                sums[i].gamma = 1;
                continue;
            }
            const double xi = a.x[i], yi = a.y[i];
            sph::ShiftingSums<T> s;
            sph::forEachCandidate<T, true>(
                cells, Vector2(xi, yi), xi, yi, pos, Kl.support2(),
                [&](std::uint32_t j, T rx, T ry, T r2, auto in) __attribute__((always_inline)) {
                    const T Vj = simd::load<T>(V + j);
                    T Wk, Fk;
                    Kl.WFIn(r2, Wk, Fk);
                    const T WV = simd::keep(Wk * Vj, in);
                    const T FV = simd::keep(Fk * Vj, in);
                    const T q = simd::keep(Wk * invWdx, in);
                    sph::shiftingPair(rx, ry, WV, FV, q, R, s);
                });
            sums[i] = sph::laneSums(s);
            sums[i].gamma += selfW0 * V[i];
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
    bool nearWall(std::ptrdiff_t i) const { return wallWithin(a, cells, kind, i, wallBand2); }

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
/// dx, dy: the shift in two padded arrays (the vector loads read past a range).
template <class Kernel> struct ShiftDivergence {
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

    template <int W>
    [[gnu::always_inline]] void run(std::ptrdiff_t i0, std::ptrdiff_t i1, sph::NoResult&) const {
        using T = std::conditional_t<W == 1, double, kernels::simd::Vd<W>>;
        namespace simd = kernels::simd;
        const Kernel Kl = K;
        const sph::FlatPositions<double> pos{a.x.data(), a.y.data()};
        const double* V = a.vol.data();
        for (std::ptrdiff_t i = i0; i < i1; ++i) {
            if (kind[i] != ParticleKind::fluid) {
                div[i] = 0;
                continue;
            }
            const double xi = a.x[i], yi = a.y[i];
            const T dxi = T{} + dx[i], dyi = T{} + dy[i];
            T s{};
            sph::forEachCandidate<T, true>(
                cells, Vector2(xi, yi), xi, yi, pos, Kl.support2(),
                [&](std::uint32_t j, T rx, T ry, T r2, auto in) __attribute__((always_inline)) {
                    const T FV = simd::keep(Kl.FIn(r2) * simd::load<T>(V + j), in);
                    const T ddx = simd::load<T>(dx + j) - dxi;
                    const T ddy = simd::load<T>(dy + j) - dyi;
                    s += (ddx * rx + ddy * ry) * FV;
                });
            div[i] = std::clamp(simd::sum(s), -maxDiv, maxDiv);
        }
    }
};

} // namespace wcsph::solvers
