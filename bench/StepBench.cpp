/// \file StepBench.cpp
/// \brief One full symplectic step of WcsphScheme (stableDeltaT + step: sort, walls, buffers,
/// two force evaluations, integration) on the still-water channel of StillChannel.hpp,
/// N = 1e4, 1e5, 1e6 fluid particles, 1 and 2 OpenMP threads; BM_Step runs the default
/// (pairPrecision single, pairLoop symmetric), BM_StepGatherPairs the float gather loop and
/// BM_StepDoublePairs the double loops at 1e5.
///
/// Counters: particle-steps/s (fluid particles times steps per wall second, the solver's own
/// unit), interactions/s (WcsphScheme::interactions(): one particle seeing one neighbour in
/// one force evaluation; the symmetric loop counts a pair once for each fluid particle it is
/// applied to, so the count is the gather form's), neighbours (mean per fluid particle and evaluation), ns/particle-step.

#include "StillChannel.hpp"

#include <benchmark/benchmark.h>
#include <omp.h>

namespace {

using namespace wcsph;

void runSteps(benchmark::State& state, bool singlePairs, bool symmetricPairs = true) {
    const int threads = static_cast<int>(state.range(1));
    omp_set_num_threads(threads);
    bench::StillChannel c = bench::makeStillChannel(state.range(0));
    c.params.singlePairs = singlePairs;
    c.params.symmetricPairs = symmetricPairs;
    boundaries::OpenBoundaries open(c.openParams);
    solvers::WcsphScheme scheme(c.params, c.set, &open);
    double time = 0;
    // Two untimed steps: the first sorts the generator order and grows the scratch arrays.
    for (int s = 0; s < 2; ++s) {
        const double dt = scheme.stableDeltaT(time);
        scheme.step(dt);
        time += dt;
    }
    const std::uint64_t i0 = scheme.interactions();
    const std::uint64_t s0 = scheme.particleSteps();
    for (auto _ : state) {
        const double dt = scheme.stableDeltaT(time);
        scheme.step(dt);
        time += dt;
    }
    const auto interactions = static_cast<double>(scheme.interactions() - i0);
    const auto particleSteps = static_cast<double>(scheme.particleSteps() - s0);
    state.counters["particle-steps/s"] =
        benchmark::Counter(particleSteps, benchmark::Counter::kIsRate);
    state.counters["interactions/s"] =
        benchmark::Counter(interactions, benchmark::Counter::kIsRate);
    state.counters["neighbours"] = interactions / (2 * particleSteps);
    state.counters["ns/particle-step"] = benchmark::Counter(
        particleSteps * 1e-9, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
    state.counters["fluid"] = particleSteps / static_cast<double>(state.iterations());
    state.counters["threads"] = threads;
}

/// The default scheme (pairPrecision single since issue 14).
void BM_Step(benchmark::State& state) { runSteps(state, true); }
/// pairPrecision double: the 4-double loops, for the comparison in one build.
void BM_StepDoublePairs(benchmark::State& state) { runSteps(state, false); }
/// pairLoop gather: the float force loop in gather form.
void BM_StepGatherPairs(benchmark::State& state) { runSteps(state, true, false); }

// Wall-clock time (OpenMP). The 1e6 case runs a fixed 3 steps per repetition (~1 s each).
BENCHMARK(BM_Step)
    ->ArgNames({"N", "threads"})
    ->ArgsProduct({{10000, 100000}, {1, 2}})
    ->UseRealTime()
    ->MinTime(1.0)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Step)
    ->ArgNames({"N", "threads"})
    ->ArgsProduct({{1000000}, {1, 2}})
    ->UseRealTime()
    ->Iterations(3)
    ->Unit(benchmark::kMillisecond);

/// The variants at 1e5, 1 and 2 threads, timed as BM_Step.
void at1e5(benchmark::internal::Benchmark* b) {
    b->ArgNames({"N", "threads"})
        ->ArgsProduct({{100000}, {1, 2}})
        ->UseRealTime()
        ->MinTime(1.0)
        ->Unit(benchmark::kMillisecond);
}
BENCHMARK(BM_StepGatherPairs)->Apply(at1e5);
BENCHMARK(BM_StepDoublePairs)->Apply(at1e5);

} // namespace

BENCHMARK_MAIN();
