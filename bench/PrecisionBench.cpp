/// \file PrecisionBench.cpp
/// \brief What single precision could gain in the force pair loop (issue 5): the continuity +
/// momentum pair sum of WcsphScheme (divergence, pressure gradient, artificial viscosity,
/// Fourtakas density diffusion, max |pi|, neighbour count) with double vectors and with float
/// vectors: the solver's own candidate loop (sph/neighbours/Candidates.hpp) and pair function
/// (sph/physics/FluidPair.hpp), instantiated for both, same flags.
///
/// Both loops are the solver's: for each fluid particle, the 3 contiguous row ranges of a
/// CellList (cell = support + skin, 4 columns), branch-free over 256-bit vectors of candidates
/// (4 doubles or 8 floats), masked beyond the support, exp by Cody-Waite reduction and a
/// polynomial (kernels::expNonPositive, the solver's: double degree 13, 1 ulp; float degree 7,
/// truncation 5e-9, below float's 6e-8 ulp). Both are compiled for x86-64-v3 (AVX2 + FMA) when
/// the CPU has it, for baseline x86-64 otherwise, in the same way. The float loop reads float
/// copies of everything, positions included: it is the upper bound of the gain (a solver that
/// keeps positions in double has to load and subtract them in double).
///
/// Case: the still-water channel of StillChannel.hpp (dx = 1 mm, h = 4/3 dx, Gaussian 3h) with
/// N = 1e5 fluid particles and small random velocity and density perturbations; 1 thread (the
/// loop has no OpenMP). Counter: interactions/s (pairs within the support per CPU second, the
/// unit of StepBench; CPU time, not wall time, because the machine is shared), and the mean
/// neighbours per fluid particle (equal in both: the float cut is widened, see pairSum).

#include "StillChannel.hpp"
#include "particles/CellList.hpp"
#include "sph/kernels/Simd.hpp"
#include "sph/neighbours/Candidates.hpp"
#include "sph/physics/FluidPair.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <type_traits>
#include <vector>

namespace {

using namespace wcsph;

using Vd4 = kernels::simd::Vd<4>;
using Vf8 = kernels::simd::Pack<float, 8>::V;

/// The vector type of one precision: 256 bits of T.
template <class T> struct Vec;
template <> struct Vec<double> {
    using V = Vd4;
};
template <> struct Vec<float> {
    using V = Vf8;
};

[[gnu::always_inline]] inline Vd4 expOf(Vd4 x) { return kernels::expNonPositive(x); }
[[gnu::always_inline]] inline Vf8 expOf(Vf8 x) { return kernels::expNonPositive(x); }

/// The pair arrays in precision T, padded by 8 values.
template <class T> struct Arrays {
    std::vector<T> x, y, ux, uy, rho, p, vol;
};

struct Case {
    ParticleSet set;
    CellList cells;
    std::vector<Vector2> pos; ///< double positions (row ranges)
    Arrays<double> d;
    Arrays<float> f;
    double h = 0, s2 = 0, invH2 = 0, fNorm = 0, eta2 = 0, viscCoeff = 0, diffCoeff = 0;
    double hgy = 0;
};

template <class T> void fill(Arrays<T>& a, const ParticleSet& ps) {
    const std::size_t n = ps.size() + 8;
    for (auto* v : {&a.x, &a.y, &a.ux, &a.uy, &a.rho, &a.p, &a.vol}) {
        v->assign(n, T(0));
    }
    for (std::size_t i = 0; i < ps.size(); ++i) {
        a.x[i] = static_cast<T>(ps.position[i].x());
        a.y[i] = static_cast<T>(ps.position[i].y());
        a.ux[i] = static_cast<T>(ps.velocity[i].x());
        a.uy[i] = static_cast<T>(ps.velocity[i].y());
        a.rho[i] = static_cast<T>(ps.rho[i]);
        a.p[i] = static_cast<T>(ps.p[i]);
        a.vol[i] = static_cast<T>(ps.mass[i] / ps.rho[i]);
    }
}

const Case& theCase() {
    static Case c = [] {
        bench::StillChannel sc = bench::makeStillChannel(100000);
        Case k;
        k.set = std::move(sc.set);
        const solvers::SchemeParams& p = sc.params;
        const kernels::RenormalisedGaussian K(p.h);
        k.h = p.h;
        k.s2 = K.support2();
        k.invH2 = 1.0 / (p.h * p.h);
        k.fNorm = K.F(0);
        k.eta2 = 0.01 * p.h * p.h;
        k.viscCoeff = p.alpha * p.h * p.eos.c0 * p.eos.rho0;
        k.diffCoeff = 2.0 * p.delta * p.h * p.eos.c0;
        k.hgy = p.eos.rho0 / (p.eos.c0 * p.eos.c0) * p.g.y();
        k.cells = CellList(p.lo, p.hi, K.support() + p.skin * p.h, 4);
        k.cells.build(k.set.position);
        k.set.permute(k.cells.order());
        std::mt19937 rng(5);
        std::uniform_real_distribution<double> du(-0.01, 0.01);
        for (std::size_t i = 0; i < k.set.size(); ++i) {
            k.set.velocity[i] = Vector2(du(rng), du(rng));
            k.set.rho[i] = 1000 + du(rng);
            k.set.p[i] = p.eos.c0 * p.eos.c0 * (k.set.rho[i] - 1000);
        }
        k.pos = k.set.position;
        fill(k.d, k.set);
        fill(k.f, k.set);
        return k;
    }();
    return c;
}

/// The Gaussian's gradient factor without the support test in precision T (as
/// kernels::RenormalisedGaussian::FIn, with the float exp for float lanes).
template <class T> struct GaussianLanes {
    T mInvH2, fNorm;
    template <class V> [[gnu::always_inline]] V FIn(V r2) const {
        return expOf(r2 * mInvH2) * fNorm;
    }
};

/// The force pair sum of every fluid particle in precision T (the solver's FluidForces with
/// the renormalised Gaussian); returns the interactions and accumulates the rates into 'out'
/// (kept, so that nothing is optimised away).
template <class T>
[[gnu::always_inline]] inline std::uint64_t pairSum(const Case& c, const Arrays<T>& a,
                                                    std::vector<T>& out) {
    namespace simd = kernels::simd;
    using V = typename Vec<T>::V;
    // The solver widens the cut by a relative 1e-10 so that lattice nodes at exactly 4 dx
    // are always inside (the Gaussian is C0: F(3h) != 0); in float that has to be more than
    // float's round-off, or those nodes fall on either side (44.6 instead of 47.6 neighbours).
    sph::FluidPairParams<T> pc;
    pc.s2 = std::is_same_v<T, float> ? static_cast<T>(c.s2 * (1 + 1e-5)) : static_cast<T>(c.s2);
    pc.eta2 = static_cast<T>(c.eta2);
    pc.viscCoeff = static_cast<T>(c.viscCoeff);
    pc.diffCoeff = static_cast<T>(c.diffCoeff);
    pc.hgy = static_cast<T>(c.hgy);
    pc.gy = 0;
    pc.h = static_cast<T>(c.h);
    const GaussianLanes<T> K{static_cast<T>(-c.invH2), static_cast<T>(c.fNorm)};
    const sph::FlatPositions<T> pos{a.x.data(), a.y.data()};
    const T* VO = a.vol.data();
    auto state = [&](std::size_t j) __attribute__((always_inline)) {
        return sph::PairState<V>{simd::load<V>(a.ux.data() + j), simd::load<V>(a.uy.data() + j),
                                 simd::load<V>(a.rho.data() + j), simd::load<V>(a.p.data() + j)};
    };
    std::uint64_t count = 0;
    const std::size_t n = c.set.size();
    for (std::size_t i = 0; i < n; ++i) {
        if (c.set.kind[i] != ParticleKind::fluid) {
            continue;
        }
        const sph::PairState<T> si{a.ux[i], a.uy[i], a.rho[i], a.p[i]};
        sph::FluidSums<V> s;
        count += sph::forEachCandidate<V, true>(
            c.cells, c.pos[i], a.x[i], a.y[i], pos, pc.s2,
            [&](std::uint32_t j, V rx, V ry, V r2, auto in) __attribute__((always_inline)) {
                const V FV = simd::keep(K.FIn(r2) * simd::load<V>(VO + j), in);
                sph::fluidPair(si, state(j), rx, ry, r2, FV, in, pc, s);
            });
        const sph::FluidSums<T> sum = sph::laneSums(s);
        const sph::FluidRates<T> r = sph::fluidRates(si, sum, pc);
        out[0] += r.ax;
        out[1] += r.ay;
        out[2] += r.drho;
        out[3] = std::max(out[3], sum.piMax);
    }
    return count;
}

#if defined(__GNUC__) && defined(__x86_64__) && !defined(__AVX2__)
#define PB_TARGET __attribute__((target("arch=x86-64-v3")))
#else
#define PB_TARGET
#endif
template <class T> PB_TARGET std::uint64_t pairSumAvx2(const Case& c, const Arrays<T>& a,
                                                        std::vector<T>& out) {
    return pairSum<T>(c, a, out);
}
template <class T> std::uint64_t pairSumBase(const Case& c, const Arrays<T>& a,
                                             std::vector<T>& out) {
    return pairSum<T>(c, a, out);
}

template <class T> void BM_PairSum(benchmark::State& state) {
    const Case& c = theCase();
    const Arrays<T>* a = nullptr;
    if constexpr (std::is_same_v<T, double>) {
        a = &c.d;
    } else {
        a = &c.f;
    }
#if defined(__GNUC__) && defined(__x86_64__)
    const bool avx2 = __builtin_cpu_supports("x86-64-v3");
#else
    const bool avx2 = false;
#endif
    std::vector<T> out(4, T(0));
    std::uint64_t pairs = 0, evals = 0;
    for (auto _ : state) {
        pairs += avx2 ? pairSumAvx2<T>(c, *a, out) : pairSumBase<T>(c, *a, out);
        ++evals;
        benchmark::DoNotOptimize(out.data());
    }
    const double nFluid = static_cast<double>(c.set.count(ParticleKind::fluid));
    state.counters["interactions/s"] =
        benchmark::Counter(static_cast<double>(pairs), benchmark::Counter::kIsRate);
    state.counters["neighbours"] = static_cast<double>(pairs) / (nFluid * evals);
    state.SetLabel(avx2 ? "x86-64-v3" : "x86-64");
}

BENCHMARK_TEMPLATE(BM_PairSum, double)->Name("BM_PairSum/double/N:100000")->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_PairSum, float)->Name("BM_PairSum/float/N:100000")->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
