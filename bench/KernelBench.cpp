/// \file KernelBench.cpp
/// \brief Throughput of the kernel functions W(r2) and F(r2) of src/sph/kernels/Kernels.hpp,
/// in evaluations per second (items_per_second), for both kernels.
///
/// The r2 values are a fixed pseudo-random sample inside the support, 4096 of them (32 kB,
/// L1-resident), so the figure is the arithmetic cost of one evaluation as a pair loop pays
/// it, not memory traffic. One accumulator, as in a pair sum.

#include "sph/kernels/Kernels.hpp"

#include <benchmark/benchmark.h>

#include <random>
#include <vector>

namespace {

using wcsph::kernels::RenormalisedGaussian;
using wcsph::kernels::WendlandC2;

constexpr double dx = 0.01;

/// Smoothing length at the ratio the solver uses for each kernel.
template <class K> K makeKernel();
template <> RenormalisedGaussian makeKernel() { return RenormalisedGaussian(4.0 / 3.0 * dx); }
template <> WendlandC2 makeKernel() { return WendlandC2(2.0 * dx); }

/// r^2 uniform in area over the support disc (as neighbours are), fixed seed.
std::vector<double> sampleR2(double support2, std::size_t n = 4096) {
    std::mt19937_64 rng(12345);
    std::uniform_real_distribution<double> u(0.0, support2);
    std::vector<double> r2(n);
    for (double& v : r2) {
        v = u(rng);
    }
    return r2;
}

template <class K> void BM_W(benchmark::State& state) {
    const K k = makeKernel<K>();
    const std::vector<double> r2 = sampleR2(k.support2());
    for (auto _ : state) {
        double sum = 0;
        for (double v : r2) {
            sum += k.W(v);
        }
        benchmark::DoNotOptimize(sum);
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * r2.size()));
    state.SetLabel(K::name);
}

template <class K> void BM_F(benchmark::State& state) {
    const K k = makeKernel<K>();
    const std::vector<double> r2 = sampleR2(k.support2());
    for (auto _ : state) {
        double sum = 0;
        for (double v : r2) {
            sum += k.F(v);
        }
        benchmark::DoNotOptimize(sum);
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * r2.size()));
    state.SetLabel(K::name);
}

/// W and F of the same pair, as the continuity + momentum loop needs both: shows whether the
/// compiler shares the exp / sqrt between them.
template <class K> void BM_WandF(benchmark::State& state) {
    const K k = makeKernel<K>();
    const std::vector<double> r2 = sampleR2(k.support2());
    for (auto _ : state) {
        double sumW = 0;
        double sumF = 0;
        for (double v : r2) {
            sumW += k.W(v);
            sumF += k.F(v);
        }
        benchmark::DoNotOptimize(sumW);
        benchmark::DoNotOptimize(sumF);
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * r2.size()));
    state.SetLabel(K::name);
}

BENCHMARK_TEMPLATE(BM_W, RenormalisedGaussian);
BENCHMARK_TEMPLATE(BM_W, WendlandC2);
BENCHMARK_TEMPLATE(BM_F, RenormalisedGaussian);
BENCHMARK_TEMPLATE(BM_F, WendlandC2);
BENCHMARK_TEMPLATE(BM_WandF, RenormalisedGaussian);
BENCHMARK_TEMPLATE(BM_WandF, WendlandC2);

} // namespace

BENCHMARK_MAIN();
