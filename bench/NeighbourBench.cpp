/// \file NeighbourBench.cpp
/// \brief Neighbour search on a still-water lattice: CellList::build, ParticleSet::permute
/// (alone and together), and a neighbour count through the solvers' candidate loop
/// (sph/neighbours/Candidates.hpp) with OpenMP at 1 and 2 threads.
///
/// Case: a block of still water, aspect ratio 10 : 1 like a channel, dx = 0.01 m,
/// h = 4/3 dx, support = cell size = 3h = 4 dx (the renormalised Gaussian of the solver);
/// N = 1e4, 1e5, 1e6. Each interior particle has 44 neighbours with r < support (plus up to 4
/// at exactly 4 dx, counted as round-off puts them) among 144 candidates in its 3 x 3 cells.
///
/// Counters: particles/s (particles binned, permuted or visited per second), interactions/s
/// (neighbour pairs i -> j within the support seen per second, = items_per_second of the
/// count loop), neighbours (mean per particle), candidates (mean per particle).

#include "particles/CellList.hpp"
#include "particles/ParticleSet.hpp"
#include "sph/neighbours/Candidates.hpp"

#include <benchmark/benchmark.h>
#include <omp.h>

#include <cmath>
#include <cstdint>
#include <vector>

namespace {

using wcsph::CellList;
using wcsph::ParticleKind;
using wcsph::ParticleSet;
using wcsph::Vector2;

constexpr double dx = 0.01;
constexpr double h = 4.0 / 3.0 * dx;
constexpr double support = 3.0 * h;

struct StillWater {
    ParticleSet set;
    CellList cells;
};

/// About n particles on a square lattice, nx : ny = 10 : 1, generated column by column
/// (y fastest) as a generator would, so that the first build() has real sorting to do.
StillWater makeStillWater(std::int64_t n) {
    const int ny = std::max(4, static_cast<int>(std::lround(std::sqrt(n / 10.0))));
    const int nx = static_cast<int>((n + ny - 1) / ny);
    const double rho0 = 1000.0;
    const double mass = rho0 * dx * dx;
    StillWater w;
    w.set.reserve(static_cast<std::size_t>(nx) * ny);
    wcsph::Label id = 0;
    for (int i = 0; i < nx; ++i) {
        for (int j = 0; j < ny; ++j) {
            w.set.add(Vector2((i + 0.5) * dx, (j + 0.5) * dx), Vector2::Zero(), rho0, 0.0, mass,
                      ParticleKind::fluid, id++);
        }
    }
    w.cells = CellList(Vector2(0, 0), Vector2(nx * dx, ny * dx), support);
    return w;
}

/// Every benchmark sets its OpenMP thread count from its second argument: the library's
/// loops (permute, later the build) may be parallel, and the count must not leak from one
/// benchmark to the next or depend on OMP_NUM_THREADS.
int setThreads(const benchmark::State& state) {
    const int threads = static_cast<int>(state.range(1));
    omp_set_num_threads(threads);
    return threads;
}

void setParticleCounters(benchmark::State& state, std::size_t n, int threads) {
    state.counters["particles/s"] = benchmark::Counter(
        static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate);
    state.counters["threads"] = threads;
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * n));
}

/// Binning alone (counting sort), from the unsorted generator order every iteration.
void BM_CellListBuild(benchmark::State& state) {
    StillWater w = makeStillWater(state.range(0));
    const int threads = setThreads(state);
    for (auto _ : state) {
        benchmark::DoNotOptimize(w.cells.build(w.set.position));
        benchmark::ClobberMemory();
    }
    setParticleCounters(state, w.set.size(), threads);
}

/// Reordering every field of the set by a cell order (the order of the first build()).
void BM_Permute(benchmark::State& state) {
    StillWater w = makeStillWater(state.range(0));
    w.cells.build(w.set.position);
    const std::vector<std::uint32_t> order = w.cells.order();
    const int threads = setThreads(state);
    for (auto _ : state) {
        w.set.permute(order);
        benchmark::ClobberMemory();
    }
    setParticleCounters(state, w.set.size(), threads);
}

/// Binning plus reordering every field of the set, the per-step cost of keeping particles
/// sorted by cell. build() reads the unsorted positions each iteration; permute() applies
/// that same order to a working copy (its cost depends on the order, not on the contents).
void BM_BuildAndPermute(benchmark::State& state) {
    StillWater w = makeStillWater(state.range(0));
    const std::vector<Vector2> unsorted = w.set.position;
    const int threads = setThreads(state);
    for (auto _ : state) {
        w.cells.build(unsorted);
        w.set.permute(w.cells.order());
        benchmark::ClobberMemory();
    }
    setParticleCounters(state, w.set.size(), threads);
}

/// Every particle visits its candidates in the three row ranges and counts those within the
/// support: the skeleton of a gather-form pair loop, with OpenMP over particles.
void BM_NeighbourCount(benchmark::State& state) {
    StillWater w = makeStillWater(state.range(0));
    w.cells.build(w.set.position);
    w.set.permute(w.cells.order());
    w.cells.build(w.set.position); // ranges for the sorted order (now the identity)
    const int threads = setThreads(state);

    const std::vector<Vector2>& x = w.set.position;
    const CellList& cells = w.cells;
    const auto n = static_cast<std::int64_t>(x.size());
    const double support2 = support * support;
    const wcsph::sph::PointPositions positions{x.data()};
    std::int64_t interactions = 0;
    std::int64_t candidates = 0;
    for (auto _ : state) {
        std::int64_t found = 0;
        std::int64_t seen = 0;
#pragma omp parallel for schedule(static) reduction(+ : found, seen)
        for (std::int64_t i = 0; i < n; ++i) {
            const Vector2 xi = x[i];
            // The solvers' candidate loop (scalar form), with an empty pair.
            found += static_cast<std::int64_t>(wcsph::sph::forEachCandidate<double, true>(
                cells, xi, xi.x(), xi.y(), positions, support2,
                [](std::uint32_t, double, double, double, wcsph::kernels::simd::AllLanes) {}));
            std::uint32_t rb[3], re[3];
            cells.rowRanges(xi, rb, re);
            seen += (re[0] - rb[0]) + (re[1] - rb[1]) + (re[2] - rb[2]);
        }
        benchmark::DoNotOptimize(found);
        interactions = found;
        candidates = seen;
    }
    state.SetItemsProcessed(state.iterations() * interactions);
    state.counters["interactions/s"] = benchmark::Counter(
        static_cast<double>(interactions), benchmark::Counter::kIsIterationInvariantRate);
    state.counters["particles/s"] = benchmark::Counter(
        static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate);
    state.counters["neighbours"] = static_cast<double>(interactions) / static_cast<double>(n);
    state.counters["candidates"] = static_cast<double>(candidates) / static_cast<double>(n);
    state.counters["threads"] = threads;
}

// Wall-clock time throughout: the CPU time of the main thread would hide the other
// thread's work.
BENCHMARK(BM_CellListBuild)
    ->ArgNames({"N", "threads"})
    ->ArgsProduct({{10000, 100000, 1000000}, {1, 2}})
    ->UseRealTime()
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Permute)
    ->ArgNames({"N", "threads"})
    ->ArgsProduct({{10000, 100000, 1000000}, {1, 2}})
    ->UseRealTime()
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_BuildAndPermute)
    ->ArgNames({"N", "threads"})
    ->ArgsProduct({{10000, 100000, 1000000}, {1, 2}})
    ->UseRealTime()
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_NeighbourCount)
    ->ArgNames({"N", "threads"})
    ->ArgsProduct({{10000, 100000, 1000000}, {1, 2}})
    ->UseRealTime()
    ->Unit(benchmark::kMicrosecond);

} // namespace

BENCHMARK_MAIN();
