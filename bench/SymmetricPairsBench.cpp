/// \file SymmetricPairsBench.cpp
/// \brief Issue 14's question 2, as a measurement: the force pair sums in the gather form
/// (each particle sums all its neighbours: every pair twice) against the symmetric form
/// (each pair once, its terms applied to both particles), on the still channel of
/// StillChannel.hpp with random velocities, one thread, 8 float lanes (AVX2), the same pair
/// arithmetic in both. A prototype of the loop, not the solver's: no walls' mirroring, no
/// finish (the rates), no threads.
///
/// The symmetric form uses the cell list's layout: cells are row-major with x fastest, so
/// the half of a particle's 3 x 3 neighbourhood that holds each pair once is two contiguous
/// ranges, its own row after itself and the row above. The j side is a read-modify-write of
/// 8 consecutive float sums per quantity. Every particle is an i (a pair counts where either
/// side is fluid); the gather form runs over the fluid particles only, as the solver's.
///
/// Counters: the interactions of the gather form and the pairs of the symmetric one, and the
/// largest difference of the two forms' sums (float round-off: the j side sums in float).

#include "StillChannel.hpp"

#include "particles/CellList.hpp"
#include "particles/ParticleSet.hpp"
#include "sph/kernels/RenormalisedGaussian.hpp"
#include "sph/kernels/Simd.hpp"
#include "sph/physics/FluidPair.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <type_traits>
#include <vector>

// The loops are compiled for AVX2 (x86-64-v3) on x86-64 and run only where the CPU has it;
// elsewhere the vector types fall back to what the compiler makes of them.
#if defined(__GNUC__) && defined(__x86_64__)
#define SYMMETRIC_BENCH_TARGET gnu::target("arch=x86-64-v3"),
#define SYMMETRIC_BENCH_X86 1
#else
#define SYMMETRIC_BENCH_TARGET
#define SYMMETRIC_BENCH_X86 0
#endif

namespace {

using namespace wcsph;
namespace simd = kernels::simd;
using T = simd::Vf<8>;
using I = simd::IntOf<T>;

/// The particles of the channel, sorted into their cells and packed in float.
struct Setup {
    ParticleSet ps;
    CellList cells;
    PairArrays a;
    std::vector<float> fluid; ///< 1 for fluid particles, 0 else (padded)
    kernels::RenormalisedGaussian K{1.0};
    sph::FluidPairParams<float> c;
    std::size_t n = 0;
};

Setup makeSetup(std::int64_t nFluid) {
    bench::StillChannel ch = bench::makeStillChannel(nFluid);
    Setup s;
    s.ps = ch.set;
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> du(-0.02, 0.02), dp(0.0, 50.0);
    for (std::size_t i = 0; i < s.ps.size(); ++i) {
        s.ps.velocity[i] = Vector2(du(rng), du(rng));
        s.ps.p[i] += dp(rng);
    }
    const solvers::SchemeParams& p = ch.params;
    s.K = kernels::RenormalisedGaussian(p.h);
    s.cells = CellList(p.lo, p.hi, s.K.support() + p.skin * p.h, 4); // the solver's xSplit
    s.cells.build(s.ps.position);
    s.ps.permute(s.cells.order());
    s.a.single = true;
    s.a.rhoRef = p.eos.rho0;
    s.a.pack(s.ps);
    s.n = s.ps.size();
    s.fluid.assign(s.n + PairArrays::padding, 0.0f);
    for (std::size_t i = 0; i < s.n; ++i) {
        s.fluid[i] = s.ps.kind[i] == ParticleKind::fluid ? 1.0f : 0.0f;
    }
    sph::FluidPairParams<double> d;
    d.s2 = s.K.support2();
    d.eta2 = 0.01 * p.h * p.h;
    d.viscCoeff = 0.02 * p.h * p.eos.c0 * p.eos.rho0;
    d.diffCoeff = 2 * 0.1 * p.h * p.eos.c0;
    d.hgx = 0;
    d.hgy = p.eos.rho0 * p.g.y() / (p.eos.c0 * p.eos.c0);
    d.h = p.h;
    s.c = sph::singlePrecision(d);
    return s;
}

/// The four sums of every particle: SUM t gradW V (x, y; t = visc pi - (p_i + p_j)), the
/// divergence SUM uIJ . gradW V, the diffusion SUM drho (-r^2 F) / (r^2 + eta^2) V.
struct Sums {
    std::vector<float> px, py, div, diff;
    void reset(std::size_t n) {
        for (auto* v : {&px, &py, &div, &diff}) {
            v->assign(n + PairArrays::padding, 0.0f);
        }
    }
};

/// The j-side sums of the symmetric form in double (the variant that keeps double's
/// precision for the ~23 terms each particle receives that way).
struct SumsDouble {
    std::vector<double> px, py, div, diff;
    void reset(std::size_t n) {
        for (auto* v : {&px, &py, &div, &diff}) {
            v->assign(n + PairArrays::padding, 0.0);
        }
    }
};

/// out[j .. j + 7] += v, in double: the 8 float lanes converted in two halves.
using D4 = simd::Vd<4>;
using F4 = simd::Vf<4>;
[[gnu::always_inline]] inline void addDouble(double* out, T v) {
    const F4 lo = __builtin_shufflevector(v, v, 0, 1, 2, 3);
    const F4 hi = __builtin_shufflevector(v, v, 4, 5, 6, 7);
    const D4 a = simd::load<D4>(out) + __builtin_convertvector(lo, D4);
    const D4 b = simd::load<D4>(out + 4) + __builtin_convertvector(hi, D4);
    __builtin_memcpy(out, &a, sizeof(D4));
    __builtin_memcpy(out + 4, &b, sizeof(D4));
}

/// The pair terms of i with the lanes j .. j + 7, without the volumes: what both forms share.
struct PairTerms {
    T tx, ty, d, df; ///< t rIJ F, uIJ . rIJ F, drho (-r^2 F) / (r^2 + eta^2)
};

[[gnu::always_inline]] inline PairTerms pairTerms(const Setup& s, float uxi, float uyi, float ri,
                                                  float pi, std::uint32_t j, T rx, T ry, T r2,
                                                  I in) {
    const PairArrays& a = s.a;
    const T F = simd::keep(s.K.FIn(r2), in);
    const T ux = uxi - simd::load<T>(a.fux.data() + j);
    const T uy = uyi - simd::load<T>(a.fuy.data() + j);
    const T rj = simd::load<T>(a.fdrho.data() + j);
    const T pj = simd::load<T>(a.fp.data() + j);
    const T inv = 1.0f / (r2 + s.c.eta2);
    const T ur = ux * rx + uy * ry;
    const T t = s.c.viscCoeff * (ur * inv) - (pi + pj);
    const T tF = t * F;
    // rho^H_j - rho^H_i = rho0 g . (r_j - r_i) / c0^2 = -(hg . rIJ)
    const T drho = rj - ri + (s.c.hgx * rx + s.c.hgy * ry);
    return {tF * rx, tF * ry, ur * F, drho * (-(r2 * F)) * inv};
}

/// The candidates j .. j + 7 of a range ending at 'end', seen from (xi, yi): relative
/// positions, r^2 and the mask of the lanes within the support (i itself excluded).
struct Lanes {
    T rx, ry, r2;
    I in;
};
[[gnu::always_inline]] inline Lanes lanesAt(const Setup& s, double xi, double yi, std::uint32_t j,
                                            std::uint32_t end, T lane) {
    const I valid = lane < static_cast<float>(end - j);
    const T rx = simd::differenceFrom<T>(xi, s.a.x.data() + j);
    const T ry = simd::differenceFrom<T>(yi, s.a.y.data() + j);
    const T r2 = rx * rx + ry * ry;
    return {rx, ry, r2, (r2 < s.c.s2) & (r2 > 0.0f) & valid};
}

/// Particle i's side: its state and its lane sums, both forms alike.
struct ISide {
    double xi, yi;
    float ux, uy, drho, p;
    T px{}, py{}, dv{}, df{};
    I cnt{};

    ISide(const PairArrays& a, std::size_t i)
        : xi(a.x[i]), yi(a.y[i]), ux(a.fux[i]), uy(a.fuy[i]), drho(a.fdrho[i]), p(a.fp[i]) {}

    [[gnu::always_inline]] PairTerms terms(const Setup& s, std::uint32_t j, const Lanes& l) const {
        return pairTerms(s, ux, uy, drho, p, j, l.rx, l.ry, l.r2, l.in);
    }
    [[gnu::always_inline]] void add(const PairTerms& q, T Vj, I in) {
        px += q.tx * Vj;
        py += q.ty * Vj;
        dv += q.d * Vj;
        df += q.df * Vj;
        cnt -= in;
    }
    /// Adds the lane sums to particle i's entries of out (float or double); the pair count.
    template <class Out> [[gnu::always_inline]] std::uint64_t addTo(Out& out, std::size_t i) const {
        using O = typename decltype(out.px)::value_type;
        out.px[i] += static_cast<O>(simd::sumDouble(px));
        out.py[i] += static_cast<O>(simd::sumDouble(py));
        out.div[i] += static_cast<O>(simd::sumDouble(dv));
        out.diff[i] += static_cast<O>(simd::sumDouble(df));
        return static_cast<std::uint64_t>(simd::sum(cnt));
    }
};

/// The gather form over the fluid particles: three row ranges per particle.
[[SYMMETRIC_BENCH_TARGET gnu::noinline]] std::uint64_t gather(const Setup& s, Sums& out) {
    const PairArrays& a = s.a;
    std::uint64_t pairs = 0;
    const T lane = simd::laneNumbers<T>();
    for (std::size_t i = 0; i < s.n; ++i) {
        if (s.ps.kind[i] != ParticleKind::fluid) {
            continue;
        }
        ISide si(a, i);
        std::uint32_t rb[3], re[3];
        s.cells.rowRanges(Vector2(si.xi, si.yi), rb, re);
        for (int row = 0; row < 3; ++row) {
            for (std::uint32_t j = rb[row]; j < re[row]; j += 8) {
                const Lanes l = lanesAt(s, si.xi, si.yi, j, re[row], lane);
                si.add(si.terms(s, j, l), simd::load<T>(a.fvol.data() + j), l.in);
            }
        }
        pairs += si.addTo(out, i);
    }
    return pairs;
}

/// The symmetric form: every particle, its own row after itself and the row above; a pair
/// counts where either side is fluid.
template <class Out>
[[SYMMETRIC_BENCH_TARGET gnu::noinline]] std::uint64_t symmetric(const Setup& s, Out& out) {
    constexpr bool jDouble = std::is_same_v<Out, SumsDouble>;
    const PairArrays& a = s.a;
    std::uint64_t pairs = 0;
    const T lane = simd::laneNumbers<T>();
    for (std::size_t i = 0; i < s.n; ++i) {
        ISide si(a, i);
        const float Vi = a.fvol[i];
        const bool fluidI = s.fluid[i] > 0;
        std::uint32_t rb[3], re[3];
        s.cells.rowRanges(Vector2(si.xi, si.yi), rb, re);
        const std::uint32_t begin[2] = {static_cast<std::uint32_t>(i + 1), rb[2]};
        const std::uint32_t end[2] = {re[1], re[2]};
        for (int r = 0; r < 2; ++r) {
            for (std::uint32_t j = begin[r]; j < end[r]; j += 8) {
                Lanes l = lanesAt(s, si.xi, si.yi, j, end[r], lane);
                if (!fluidI) {
                    l.in = l.in & (simd::load<T>(s.fluid.data() + j) > 0.0f);
                }
                const PairTerms q = si.terms(s, j, l);
                si.add(q, simd::load<T>(a.fvol.data() + j), l.in);
                // j: grad_j W_ji = -rIJ F, uJI . rJI = uIJ . rIJ, drho changes sign.
                if constexpr (jDouble) {
                    addDouble(out.px.data() + j, -(q.tx * Vi));
                    addDouble(out.py.data() + j, -(q.ty * Vi));
                    addDouble(out.div.data() + j, q.d * Vi);
                    addDouble(out.diff.data() + j, -(q.df * Vi));
                } else {
                    const T oxj = simd::load<T>(out.px.data() + j) - q.tx * Vi;
                    const T oyj = simd::load<T>(out.py.data() + j) - q.ty * Vi;
                    const T odj = simd::load<T>(out.div.data() + j) + q.d * Vi;
                    const T ofj = simd::load<T>(out.diff.data() + j) - q.df * Vi;
                    __builtin_memcpy(out.px.data() + j, &oxj, sizeof(T));
                    __builtin_memcpy(out.py.data() + j, &oyj, sizeof(T));
                    __builtin_memcpy(out.div.data() + j, &odj, sizeof(T));
                    __builtin_memcpy(out.diff.data() + j, &ofj, sizeof(T));
                }
            }
        }
        pairs += si.addTo(out, i);
    }
    return pairs;
}

/// The largest difference of the two forms over the fluid particles, relative to the
/// largest |sum| of each quantity.
template <class Y> double largestDifference(const Setup& s, const Sums& g, const Y& y) {
    double worst = 0;
    const std::vector<float>* gs[4] = {&g.px, &g.py, &g.div, &g.diff};
    const decltype(y.px)* ys[4] = {&y.px, &y.py, &y.div, &y.diff};
    for (int q = 0; q < 4; ++q) {
        double big = 0, diff = 0;
        for (std::size_t i = 0; i < s.n; ++i) {
            if (s.ps.kind[i] == ParticleKind::fluid) {
                const double gi = (*gs[q])[i], yi = static_cast<double>((*ys[q])[i]);
                big = std::max(big, std::abs(gi));
                diff = std::max(diff, std::abs(gi - yi));
            }
        }
        worst = std::max(worst, big > 0 ? diff / big : diff);
    }
    return worst;
}

/// form: 0 gather, 1 symmetric (j side in float), 2 symmetric (j side in double).
void run(benchmark::State& state, int form) {
#if SYMMETRIC_BENCH_X86
    if (!__builtin_cpu_supports("avx2") || !__builtin_cpu_supports("fma")) {
        state.SkipWithError("needs AVX2 and FMA");
        return;
    }
#endif
    const Setup s = makeSetup(state.range(0));
    Sums g, y;
    SumsDouble yd;
    g.reset(s.n);
    y.reset(s.n);
    yd.reset(s.n);
    const std::uint64_t gp = gather(s, g);
    const std::uint64_t sp = symmetric(s, y);
    symmetric(s, yd);
    Sums out;
    SumsDouble outD;
    for (auto _ : state) {
        if (form == 2) {
            outD.reset(s.n);
            benchmark::DoNotOptimize(symmetric(s, outD));
            benchmark::DoNotOptimize(outD.px.data());
        } else {
            out.reset(s.n);
            benchmark::DoNotOptimize(form == 1 ? symmetric(s, out) : gather(s, out));
            benchmark::DoNotOptimize(out.px.data());
        }
    }
    // The gather counts a fluid-fluid pair twice (once from each side) and a pair of a fluid
    // particle with a wall or buffer particle once; the symmetric form counts each once.
    state.counters["interactions (gather)"] = static_cast<double>(gp);
    state.counters["pairs (symmetric)"] = static_cast<double>(sp);
    state.counters["max rel diff"] = largestDifference(s, g, y);
    state.counters["max rel diff, j double"] = largestDifference(s, g, yd);
}

void BM_GatherPairs(benchmark::State& state) { run(state, 0); }
void BM_SymmetricPairs(benchmark::State& state) { run(state, 1); }
void BM_SymmetricPairsDoubleJ(benchmark::State& state) { run(state, 2); }

BENCHMARK(BM_GatherPairs)->Arg(100000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SymmetricPairs)->Arg(100000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SymmetricPairsDoubleJ)->Arg(100000)->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
