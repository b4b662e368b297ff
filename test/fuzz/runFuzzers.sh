#!/bin/bash
# Build the libFuzzer targets with clang in a separate build folder and run each one for a
# bounded time on a copy of its seed corpus.
#   test/fuzz/runFuzzers.sh [SECONDS]     (default 60 per target)
# Environment: WCSPH_FUZZ_BUILD (default <project>/build-fuzzers: not build-fuzz, which is
# './Allwmake -fuzz's build of the whole project from another source folder).
# Exit status: 0 when no target found a crash, a leak, a timeout or an out-of-memory.
# Findings are left in <build>/artifacts/<name>/ (crash-*, leak-*, timeout-*, oom-*); turn each
# into a regression test before fixing it.
set -euo pipefail

seconds=${1:-60}
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=${WCSPH_FUZZ_BUILD:-$root/build-fuzzers}

mkdir -p "$build"
CXX=clang++ cmake -S "$root/test/fuzz" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DWCSPH_FUZZ=ON > "$build/configure.log" 2>&1 || { cat "$build/configure.log"; exit 1; }
cmake --build "$build" -j"$(nproc)"

status=0
found=0
for exe in "$build"/*Fuzz; do
    [ -x "$exe" ] || continue
    found=1
    name=$(basename "$exe")
    name=${name%Fuzz}
    seeds=$root/test/fuzz/corpus/$name
    work=$build/corpus/$name
    artifacts=$build/artifacts/$name
    rm -rf "$work"
    mkdir -p "$work" "$artifacts"
    if [ -d "$seeds" ]; then
        cp "$seeds"/* "$work"/
    fi
    # The inputs that once crashed a target (test/fuzz/regressions/<name>/) seed it too.
    if [ -d "$root/test/fuzz/regressions/$name" ]; then
        cp "$root/test/fuzz/regressions/$name"/* "$work"/
    fi
    echo "== $name: fuzzing for ${seconds}s (corpus $work)"
    if ! "$exe" -max_total_time="$seconds" -max_len=4096 -timeout=10 -rss_limit_mb=2048 \
            -print_final_stats=1 -artifact_prefix="$artifacts/" "$work"; then
        echo "== $name: FAILED; see $artifacts" >&2
        status=1
    else
        echo "== $name: no crash, hang or leak"
    fi
done
if [ "$found" = 0 ]; then
    echo "no fuzz targets built in $build" >&2
    exit 1
fi
exit $status
