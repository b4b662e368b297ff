/// \file PrecisionBench.cpp
/// \brief What single precision could gain in the force pair loop (issue 5): the continuity +
/// momentum pair sum of WcsphScheme (forceRange: divergence, pressure gradient, artificial
/// viscosity, Fourtakas density diffusion, max |pi|, neighbour count) written once with double
/// vectors and once with float vectors, same structure, same flags.
///
/// Both loops are the solver's: for each fluid particle, the 3 contiguous row ranges of a
/// CellList (cell = support + skin, 4 columns), branch-free over 256-bit vectors of candidates
/// (4 doubles or 8 floats), masked beyond the support, exp by Cody-Waite reduction and a
/// polynomial (double: the solver's kernels::expNonPositive, degree 13, 1 ulp; float: degree 7,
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

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <type_traits>
#include <vector>

#pragma GCC diagnostic ignored "-Wpsabi"

namespace {

using namespace wcsph;

typedef double Vd4 __attribute__((vector_size(32)));
typedef std::int64_t Vi4 __attribute__((vector_size(32)));
typedef float Vf8 __attribute__((vector_size(32)));
typedef std::int32_t Vj8 __attribute__((vector_size(32)));

/// The vector types of one precision: 256 bits of T, and the integer mask of the same shape.
template <class T> struct Vec;
template <> struct Vec<double> {
    using V = Vd4;
    using I = Vi4;
    static constexpr int lanes = 4;
};
template <> struct Vec<float> {
    using V = Vf8;
    using I = Vj8;
    static constexpr int lanes = 8;
};

template <class V, class T> [[gnu::always_inline]] inline V load(const T* p) {
    V v;
    std::memcpy(&v, p, sizeof(v));
    return v;
}
template <class V, class I> [[gnu::always_inline]] inline V keep(V v, I m) {
    return (V)((I)v & m);
}
template <class V> [[gnu::always_inline]] inline V maxOf(V a, V b) { return a > b ? a : b; }
template <class V> [[gnu::always_inline]] inline auto maxLane(V v) {
    auto m = v[0];
    for (int l = 1; l < static_cast<int>(sizeof(V) / sizeof(v[0])); ++l) {
        m = m > v[l] ? m : v[l];
    }
    return m;
}
template <class V> [[gnu::always_inline]] inline auto sum(V v) {
    auto s = v[0];
    for (int l = 1; l < static_cast<int>(sizeof(V) / sizeof(v[0])); ++l) {
        s += v[l];
    }
    return s;
}

/// exp(x), x <= 0, float lanes: the same method as kernels::expNonPositive with float
/// constants and a degree-7 polynomial.
[[gnu::always_inline]] inline Vf8 expNonPositiveF(Vf8 x) {
    constexpr float log2e = 1.44269504f;
    constexpr float ln2Hi = 0.693145752f; // ln2 with the low 12 bits zero
    constexpr float ln2Lo = 1.42860677e-6f;
    constexpr float shifter = 0x1.8p23f;
    x = x > -87.0f ? x : Vf8{} - 87.0f;
    const Vf8 kShifted = x * log2e + shifter;
    const Vf8 k = kShifted - shifter;
    const Vf8 r = (x - k * ln2Hi) - k * ln2Lo;
    Vf8 e = Vf8{} + 1.0f / 5040.0f;
    e = e * r + 1.0f / 720.0f;
    e = e * r + 1.0f / 120.0f;
    e = e * r + 1.0f / 24.0f;
    e = e * r + 1.0f / 6.0f;
    e = e * r + 0.5f;
    e = e * r + 1.0f;
    e = e * r + 1.0f;
    const Vj8 scale = (Vj8)kShifted << 23;
    return (Vf8)((Vj8)e + scale);
}
[[gnu::always_inline]] inline Vd4 expOf(Vd4 x) { return kernels::expNonPositive(x); }
[[gnu::always_inline]] inline Vf8 expOf(Vf8 x) { return expNonPositiveF(x); }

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

/// The force pair sum of every fluid particle in precision T (WcsphScheme's forceRange, with
/// the renormalised Gaussian); returns the interactions and accumulates the rates into 'out'
/// (kept, so that nothing is optimised away).
template <class T>
[[gnu::always_inline]] inline std::uint64_t pairSum(const Case& c, const Arrays<T>& a,
                                                    std::vector<T>& out) {
    using V = typename Vec<T>::V;
    using I = typename Vec<T>::I;
    constexpr int W = Vec<T>::lanes;
    const T* X = a.x.data();
    const T* Y = a.y.data();
    const T* UX = a.ux.data();
    const T* UY = a.uy.data();
    const T* R = a.rho.data();
    const T* P = a.p.data();
    const T* VO = a.vol.data();
    // The solver widens the cut by a relative 1e-10 so that lattice nodes at exactly 4 dx
    // are always inside (the Gaussian is C0: F(3h) != 0); in float that has to be more than
    // float's round-off, or those nodes fall on either side (44.6 instead of 47.6 neighbours).
    const T s2 = std::is_same_v<T, float> ? static_cast<T>(c.s2 * (1 + 1e-5))
                                          : static_cast<T>(c.s2);
    const T eta2 = static_cast<T>(c.eta2);
    const T mInvH2 = static_cast<T>(-c.invH2), fNorm = static_cast<T>(c.fNorm);
    const T hgy = static_cast<T>(c.hgy);
    const T visc = static_cast<T>(c.viscCoeff), diffC = static_cast<T>(c.diffCoeff);
    V lane{};
    for (int l = 0; l < W; ++l) {
        lane[l] = static_cast<T>(l);
    }
    using Int = std::remove_reference_t<decltype(I{}[0])>;
    const Int absMask = std::numeric_limits<Int>::max();
    std::uint64_t count = 0;
    const std::size_t n = c.set.size();
    for (std::size_t i = 0; i < n; ++i) {
        if (c.set.kind[i] != ParticleKind::fluid) {
            continue;
        }
        const T xi = X[i], yi = Y[i], uxi = UX[i], uyi = UY[i], rhoI = R[i], pI = P[i];
        std::uint32_t rb[3], re[3];
        c.cells.rowRanges(c.pos[i], rb, re);
        V vDiv{}, vPx{}, vPy{}, vVx{}, vVy{}, vDiff{}, vPi{};
        I vCnt{};
        for (int row = 0; row < 3; ++row) {
            const std::uint32_t b = rb[row], e = re[row];
            for (std::uint32_t j = b; j < e; j += W) {
                const I valid = lane < static_cast<T>(e - j);
                const V rx = xi - load<V>(X + j);
                const V ry = yi - load<V>(Y + j);
                const V r2 = rx * rx + ry * ry;
                const I in = (r2 < s2) & (r2 > T(0)) & valid;
                const V FV = keep(expOf(r2 * mInvH2) * fNorm * load<V>(VO + j), in);
                const V gx = rx * FV;
                const V gy = ry * FV;
                const V uxIJ = uxi - load<V>(UX + j);
                const V uyIJ = uyi - load<V>(UY + j);
                vDiv += uxIJ * gx + uyIJ * gy;
                const V pSum = pI + load<V>(P + j);
                vPx -= pSum * gx;
                vPy -= pSum * gy;
                const V inv = T(1) / (r2 + eta2);
                const V piIJ = (uxIJ * rx + uyIJ * ry) * inv;
                vVx += piIJ * gx;
                vVy += piIJ * gy;
                vPi = maxOf(vPi, keep(piIJ, in & absMask));
                const V dRho = (load<V>(R + j) - rhoI) + hgy * ry;
                vDiff += dRho * (-r2 * FV) * inv;
                vCnt -= in;
            }
        }
        const T invRho = T(1) / rhoI;
        out[0] += invRho * (sum(vPx) + visc * sum(vVx));
        out[1] += invRho * (sum(vPy) + visc * sum(vVy));
        out[2] += rhoI * sum(vDiv) + diffC * sum(vDiff);
        out[3] = std::max(out[3], maxLane(vPi));
        count += static_cast<std::uint64_t>(sum(vCnt));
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
