#pragma once
/// \file FluidForces.hpp
/// \brief The force evaluation as a body of sph::NeighbourLoop: for every fluid particle,
/// the pair terms (sph/physics/FluidPair.hpp) over its neighbour candidates
/// (sph/neighbours/Candidates.hpp), then its rates. Gather form: each particle sums over
/// its own neighbours and writes only itself. Non-fluid particles get zero rates.

#include "particles/CellList.hpp"
#include "particles/ParticleSet.hpp"
#include "sph/neighbours/Candidates.hpp"
#include "sph/neighbours/CompactedCandidates.hpp"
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

/// single: the AVX2 path runs 8 float lanes (sphSchemes pairPrecision single): relative
/// positions, the state of the neighbours (PairArrays' float copies, density as rho - rho0)
/// and the pair terms in float, the lane sums and the rates in double. The other paths
/// (scalar, 2-wide) stay double. 'compacted' (WCSPH_FLOAT_LOOP=packed): the float path packs
/// each particle's neighbours first (CompactedCandidates.hpp), so the pair terms run on full
/// vectors; measured slower on the jump tutorial, so off by default (doc/performance.md).
template <class Kernel, bool single = false> struct FluidForces {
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
    bool compacted = false; ///< float path: pack the neighbours, then the pair terms

    template <int W>
    [[gnu::always_inline]] void run(std::ptrdiff_t i0, std::ptrdiff_t i1, ForceMax& m) const {
        if constexpr (single && W == 4) {
#if WCSPH_COMPACTED_LOOPS
            if (compacted) {
                runCompacted(i0, i1, m);
                return;
            }
#endif
            runLanes<kernels::simd::Vf<8>>(i0, i1, m);
        } else {
            runLanes<std::conditional_t<W == 1, double, kernels::simd::Vd<W>>>(i0, i1, m);
        }
    }

    template <class T>
    [[gnu::always_inline]] void runLanes(std::ptrdiff_t i0, std::ptrdiff_t i1, ForceMax& m) const {
        namespace simd = kernels::simd;
        using E = simd::ElementOf<T>;
        constexpr bool f32 = std::is_same_v<E, float>;
        const Kernel Kl = K; // a local copy: its constants stay in registers
        sph::FluidPairParams<E> ce;
        if constexpr (f32) {
            ce = sph::singlePrecision(c);
        } else {
            ce = c;
        }
        const sph::FlatPositions<double> pos{a.x.data(), a.y.data()};
        const E* V;
        if constexpr (f32) {
            V = a.fvol.data();
        } else {
            V = a.vol.data();
        }
        for (std::ptrdiff_t i = i0; i < i1; ++i) {
            if (kind[i] != ParticleKind::fluid) {
                acc[i].setZero();
                drho[i] = 0;
                continue;
            }
            const double xi = a.x[i], yi = a.y[i];
            const sph::PairState<double> si = stateDouble(i);
            sph::PairState<E> se;
            if constexpr (f32) {
                se = {static_cast<float>(si.ux), static_cast<float>(si.uy),
                      static_cast<float>(si.rho - a.rhoRef), static_cast<float>(si.p)};
            } else {
                se = si;
            }
            sph::FluidSums<T> s;
            const std::uint64_t count = sph::forEachCandidate<T, true>(
                cells, Vector2(xi, yi), xi, yi, pos, ce.s2,
                [&](std::uint32_t j, T rx, T ry, T r2, auto in) __attribute__((always_inline)) {
                    // grad_i W_ij V_j = rIJ FV; F for every lane, then masked.
                    const T FV = simd::keep(Kl.FIn(r2) * simd::load<T>(V + j), in);
                    sph::fluidPair(se, state<T>(j), rx, ry, r2, FV, in, ce, s);
                });
            if constexpr (f32) {
                finish(i, si, sph::laneSumsDouble(s), count, m);
            } else {
                finish(i, si, sph::laneSums(s), count, m);
            }
        }
    }

#if WCSPH_COMPACTED_LOOPS
    /// The float path in two passes: each particle's neighbours packed (relative position,
    /// r^2, V, u, rho - rho0, p), then the kernel and the pair terms on full vectors. Its
    /// own function with the AVX2 target: the packing uses AVX2 intrinsics, which cannot be
    /// inlined into the generic template above (it is compiled for every width).
    [[gnu::target("arch=x86-64-v3"), gnu::noinline]] void
    runCompacted(std::ptrdiff_t i0, std::ptrdiff_t i1, ForceMax& m) const {
        namespace simd = kernels::simd;
        using T = simd::Vf<8>;
        const Kernel Kl = K; // a local copy: its constants stay in registers
        const sph::FluidPairParams<float> ce = sph::singlePrecision(c);
        const sph::FlatPositions<double> pos{a.x.data(), a.y.data()};
        const float* const fields[5] = {a.fvol.data(), a.fux.data(), a.fuy.data(),
                                        a.fdrho.data(), a.fp.data()};
        sph::CompactedNeighbours<5> buf;
        for (std::ptrdiff_t i = i0; i < i1; ++i) {
            if (kind[i] != ParticleKind::fluid) {
                acc[i].setZero();
                drho[i] = 0;
                continue;
            }
            const double xi = a.x[i], yi = a.y[i];
            const sph::PairState<double> si = stateDouble(i);
            const sph::PairState<float> se{static_cast<float>(si.ux), static_cast<float>(si.uy),
                                           static_cast<float>(si.rho - a.rhoRef),
                                           static_cast<float>(si.p)};
            sph::FluidSums<T> s;
            const std::uint64_t count = sph::forEachNeighbourCompacted<5, true>(
                cells, Vector2(xi, yi), xi, yi, pos, ce.s2, fields, buf,
                [&](T rx, T ry, T r2, const T (&f)[5], auto in) __attribute__((always_inline)) {
                    // grad_i W_ij V_j = rIJ FV; padding lanes have V = 0 and are masked.
                    const T FV = simd::keep(Kl.FIn(r2) * f[0], in);
                    sph::fluidPair(se, sph::PairState<T>{f[1], f[2], f[3], f[4]}, rx, ry, r2, FV,
                                   in, ce, s);
                });
            finish(i, si, sph::laneSumsDouble(s), count, m);
        }
    }
#endif

    /// Particle i's rates from its summed pair terms, and its part of the step's extremes.
    [[gnu::always_inline]] void finish(std::ptrdiff_t i, const sph::PairState<double>& si,
                                       const sph::FluidSums<double>& sum, std::uint64_t count,
                                       ForceMax& m) const {
        const sph::FluidRates<double> r = sph::fluidRates(si, sum, c);
        const Vector2 acc1(r.ax, r.ay);
        acc[i] = acc1;
        drho[i] = r.drho;
        m.a2 = std::max(m.a2, acc1.squaredNorm());
        m.visc = std::max(m.visc, c.h * sum.piMax);
        m.u2 = std::max(m.u2, si.ux * si.ux + si.uy * si.uy);
        m.count += count;
    }

    [[gnu::always_inline]] sph::PairState<double> stateDouble(std::size_t i) const {
        return {a.ux[i], a.uy[i], a.rho[i], a.p[i]};
    }

    /// The neighbours' state from j on: double, or the float copies (density as rho - rho0:
    /// only differences of it enter the pair terms).
    template <class T> [[gnu::always_inline]] sph::PairState<T> state(std::size_t j) const {
        namespace simd = kernels::simd;
        if constexpr (std::is_same_v<simd::ElementOf<T>, float>) {
            return {simd::load<T>(a.fux.data() + j), simd::load<T>(a.fuy.data() + j),
                    simd::load<T>(a.fdrho.data() + j), simd::load<T>(a.fp.data() + j)};
        } else {
            return {simd::load<T>(a.ux.data() + j), simd::load<T>(a.uy.data() + j),
                    simd::load<T>(a.rho.data() + j), simd::load<T>(a.p.data() + j)};
        }
    }
};

} // namespace wcsph::solvers
