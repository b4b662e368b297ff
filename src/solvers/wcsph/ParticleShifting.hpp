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

#include <cstdint>
#include <type_traits>

namespace wcsph::solvers {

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

    template <int W>
    [[gnu::always_inline]] void run(std::ptrdiff_t i0, std::ptrdiff_t i1, sph::NoResult&) const {
        using T = std::conditional_t<W == 1, double, kernels::simd::Vd<W>>;
        namespace simd = kernels::simd;
        const Kernel Kl = K; // a local copy: its constants stay in registers
        const sph::FlatPositions<double> pos{a.x.data(), a.y.data()};
        const double* V = a.vol.data();
        const Scalar selfW0 = Kl.W(0.0);
        for (std::ptrdiff_t i = i0; i < i1; ++i) {
            if (kind[i] != ParticleKind::fluid) {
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

    template <int W>
    [[gnu::always_inline]] void run(std::ptrdiff_t i0, std::ptrdiff_t i1, sph::NoResult&) const {
        for (std::ptrdiff_t i = i0; i < i1; ++i) {
            if (kind[i] != ParticleKind::fluid) {
                shift[i].setZero();
                continue;
            }
            const Scalar gamma = sums[i].gamma;
            const bool inside = gamma >= p.nearSurface; // not a surface particle itself
            shift[i] = sph::shiftFrom(sums[i], D, 0.0, maxShift, p, inside && nearSurface(i));
        }
    }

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

} // namespace wcsph::solvers
