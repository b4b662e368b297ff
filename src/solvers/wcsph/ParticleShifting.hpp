#pragma once
/// \file ParticleShifting.hpp
/// \brief Particle shifting as a body of sph::NeighbourLoop (sph/physics/ShiftingPair.hpp):
/// the shift of every fluid particle from its neighbour candidates, written into its own
/// entry only (gather form), at this machine's instruction set like the force loop.

#include "particles/CellList.hpp"
#include "particles/ParticleSet.hpp"
#include "sph/neighbours/Candidates.hpp"
#include "sph/neighbours/NeighbourLoop.hpp"
#include "sph/physics/ShiftingPair.hpp"

#include <cstdint>
#include <type_traits>

namespace wcsph::solvers {

template <class Kernel> struct ParticleShifting {
    using Result = sph::NoResult;
    static constexpr bool hasScalar = true;
    static constexpr std::ptrdiff_t blockSize = 128;

    const PairArrays& a; ///< the state after the corrector (positions, V = m/rho)
    const CellList& cells;
    const ParticleKind* kind;
    Kernel K;
    sph::ShiftingParams p;
    Scalar D;        ///< C Ma (2h)^2 [m2]
    Scalar invWdx;   ///< 1 / W(dx)
    Scalar maxShift; ///< [m]
    Vector2* shift;  ///< out

    template <int W>
    [[gnu::always_inline]] void run(std::ptrdiff_t i0, std::ptrdiff_t i1, sph::NoResult&) const {
        using T = std::conditional_t<W == 1, double, kernels::simd::Vd<W>>;
        namespace simd = kernels::simd;
        const Kernel Kl = K; // a local copy: its constants stay in registers
        const sph::FlatPositions<double> pos{a.x.data(), a.y.data()};
        const double* V = a.vol.data();
        const Scalar selfW0 = Kl.W(0.0);
        const Scalar R = p.antiClumping;
        for (std::ptrdiff_t i = i0; i < i1; ++i) {
            if (kind[i] != ParticleKind::fluid) {
                shift[i].setZero();
                continue;
            }
            const double xi = a.x[i], yi = a.y[i];
            sph::ShiftingSums<T> s;
            sph::forEachCandidate<T, true>(
                cells, Vector2(xi, yi), xi, yi, pos, Kl.support2(),
                [&](std::uint32_t j, T rx, T ry, T r2, auto in) __attribute__((always_inline)) {
                    const T Vj = simd::load<T>(V + j);
                    const T WV = simd::keep(Kl.WIn(r2) * Vj, in);
                    const T FV = simd::keep(Kl.FIn(r2) * Vj, in);
                    // 1/(W(dx) V_j) for lanes in the support, 0 elsewhere (WV is 0 there).
                    const T invWdxV = simd::keep(invWdx / Vj, in);
                    sph::shiftingPair(rx, ry, WV, FV, invWdxV, R, s);
                });
            shift[i] = sph::shiftFrom(sph::laneSums(s), D, selfW0 * V[i], maxShift, p);
        }
    }
};

} // namespace wcsph::solvers
