#!/bin/bash
# bench/run.sh: build the benchmarks (Release, in their own build folder) and run them all.
#
#   bench/run.sh [benchmark options]        e.g. bench/run.sh --benchmark_filter=NeighbourCount
#
# Each program runs with --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
# (mean, median, stddev, cv of 5 runs) and writes JSON to
#   <build>/results/<date>-<rev>/<Program>.json
# next to machine.txt (CPU, cores, compiler, revision). Google Benchmark's JSON "context"
# repeats the machine data. The console shows the same table.
#
# Environment:
#   WCSPH_BENCH_BUILD       build folder (default: <repo>/build-bench; git-ignored)
#   WCSPH_BENCH_REPS        repetitions (default 5)
#   WCSPH_BENCH_CMAKE_ARGS  extra CMake arguments, e.g. "-DWCSPH_NATIVE=ON"
#   JOBS                    build jobs (default: nproc)
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${WCSPH_BENCH_BUILD:-$root/build-bench}
reps=${WCSPH_BENCH_REPS:-5}
jobs=${JOBS:-$(nproc)}

echo "== configure and build the benchmarks in $build (Release)"
mkdir -p "$build"
# shellcheck disable=SC2086 # WCSPH_BENCH_CMAKE_ARGS is a list of arguments
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DWCSPH_BUILD_TESTS=OFF \
    -DWCSPH_BUILD_BENCH=ON ${WCSPH_BENCH_CMAKE_ARGS:-} > "$build/configure.log" 2>&1 || {
    cat "$build/configure.log"
    echo "run.sh: CMake configure failed" >&2
    exit 1
}
cmake --build "$build" -j"$jobs" --target wcsph_benchmarks

rev=$(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo unknown)
if [ -n "$(git -C "$root" status --porcelain --untracked-files=no 2>/dev/null)" ]; then
    rev="$rev-dirty"
fi
out="$build/results/$(date +%Y%m%d-%H%M%S)-$rev"
mkdir -p "$out"
{
    echo "revision: $rev"
    echo "date: $(date -Is)"
    echo "host: $(uname -n) $(uname -srm)"
    lscpu 2>/dev/null | grep -E '^(Model name|CPU\(s\)|Thread|Core|Socket|CPU max MHz|L1d|L2|L3)' || true
    echo "compiler: $(c++ --version | head -1)"
    echo "OMP_NUM_THREADS: ${OMP_NUM_THREADS:-unset} (the benchmarks set their own thread counts)"
} > "$out/machine.txt"
cat "$out/machine.txt"

for exe in "$build"/bench/*Bench; do
    [ -x "$exe" ] || continue
    name=$(basename "$exe")
    echo "== $name"
    "$exe" --benchmark_repetitions="$reps" --benchmark_report_aggregates_only=true \
        --benchmark_out="$out/$name.json" --benchmark_out_format=json "$@"
done
echo "== results in $out"
