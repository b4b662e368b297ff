#pragma once
/// \file FluidForces.hpp
/// \brief The force evaluation as a body of sph::NeighbourLoop: for every fluid particle,
/// the pair terms (sph/physics/FluidPair.hpp) over its neighbour candidates
/// (sph/neighbours/Candidates.hpp), then its rates. Gather form: each particle sums over
/// its own neighbours and writes only itself. Non-fluid particles get zero rates.

#include "particles/CellList.hpp"
#include "particles/ParticleSet.hpp"
#include "sph/neighbours/Candidates.hpp"
#include "sph/physics/FluidPair.hpp"

#include <algorithm>
#include <cstdint>
#include <type_traits>

namespace wcsph::solvers {

/// What the force loop reduces over particles (max and integer sums: order-independent, so
/// any OpenMP schedule gives the same values).
struct ForceMax {
    double a2 = 0;   ///< max |a|^2 over fluid
    double visc = 0; ///< max h |pi_ij| over fluid pairs
    double u2 = 0;   ///< max |u|^2 over fluid
    std::uint64_t count = 0; ///< interactions

    void merge(const ForceMax& o) {
        a2 = std::max(a2, o.a2);
        visc = std::max(visc, o.visc);
        u2 = std::max(u2, o.u2);
        count += o.count;
    }
};

template <class Kernel> struct FluidForces {
    using Result = ForceMax;
    static constexpr bool hasScalar = true;
    static constexpr std::ptrdiff_t blockSize = 128;

    const PairArrays& a; ///< the state, packed after the walls' update
    const CellList& cells;
    const ParticleKind* kind;
    Kernel K;
    sph::FluidPairParams<double> c;
    Vector2* acc;  ///< out: acceleration [m/s2]
    Scalar* drho;  ///< out: density rate [kg/(m3 s)]

    template <int W>
    [[gnu::always_inline]] void run(std::ptrdiff_t i0, std::ptrdiff_t i1, ForceMax& m) const {
        using T = std::conditional_t<W == 1, double, kernels::simd::Vd<W>>;
        namespace simd = kernels::simd;
        const Kernel Kl = K; // a local copy: its constants stay in registers
        const sph::FlatPositions<double> pos{a.x.data(), a.y.data()};
        const double* V = a.vol.data();
        for (std::ptrdiff_t i = i0; i < i1; ++i) {
            if (kind[i] != ParticleKind::fluid) {
                acc[i].setZero();
                drho[i] = 0;
                continue;
            }
            const double xi = a.x[i], yi = a.y[i];
            const sph::PairState<double> si = state<double>(i);
            sph::FluidSums<T> s;
            const std::uint64_t count = sph::forEachCandidate<T, true>(
                cells, Vector2(xi, yi), xi, yi, pos, c.s2,
                [&](std::uint32_t j, T rx, T ry, T r2, auto in) __attribute__((always_inline)) {
                    // grad_i W_ij V_j = rIJ FV; F for every lane, then masked.
                    const T FV = simd::keep(Kl.FIn(r2) * simd::load<T>(V + j), in);
                    sph::fluidPair(si, state<T>(j), rx, ry, r2, FV, in, c, s);
                });
            const sph::FluidSums<double> sum = sph::laneSums(s);
            const sph::FluidRates<double> r = sph::fluidRates(si, sum, c);
            const Vector2 acc1(r.ax, r.ay);
            acc[i] = acc1;
            drho[i] = r.drho;
            m.a2 = std::max(m.a2, acc1.squaredNorm());
            m.visc = std::max(m.visc, c.h * sum.piMax);
            m.u2 = std::max(m.u2, si.ux * si.ux + si.uy * si.uy);
            m.count += count;
        }
    }

    template <class T> [[gnu::always_inline]] sph::PairState<T> state(std::size_t j) const {
        namespace simd = kernels::simd;
        return {simd::load<T>(a.ux.data() + j), simd::load<T>(a.uy.data() + j),
                simd::load<T>(a.rho.data() + j), simd::load<T>(a.p.data() + j)};
    }
};

} // namespace wcsph::solvers
