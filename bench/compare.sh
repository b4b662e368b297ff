#!/bin/bash
# bench/compare.sh: the benchmarks of an earlier revision against the current tree, side by
# side on this machine, in one run.
#
#   bench/compare.sh <git-rev> [benchmark options]
#   bench/compare.sh HEAD~3 --benchmark_filter='NeighbourCount/N:100000'
#
# 1. Checks <git-rev> out into a temporary worktree under /tmp and builds its benchmarks
#    (Release) there; builds the current working tree (uncommitted changes included) in
#    <repo>/build-bench (WCSPH_BENCH_BUILD), as run.sh does.
# 2. Runs the two builds interleaved, old then current, WCSPH_BENCH_ROUNDS times (default 5):
#    A B A B ..., each program once per round with one repetition, so that drifts of the
#    machine (other load, clock) hit both alike.
# 3. Prints, per benchmark, the median wall time of each side over the rounds and the ratio
#    current/old (< 1: the current tree is faster). Benchmarks that exist on one side only
#    are listed as absent there.
# The worktree and its build are removed at the end; the JSON of every run is kept in
# <build>/compare/<date>-<rev>/ for inspection.
# 4. With WCSPH_BENCH_TUTORIAL=<tutorial folder, relative to the repository> (e.g.
#    tutorials/hydraulicJump/fullJump), both builds also build wcsphFoam and jumpGenerate,
#    and each round runs that tutorial's first WCSPH_BENCH_TUTORIAL_END seconds (2) at
#    WCSPH_BENCH_THREADS threads (all cores) through bench/tutorialBench.sh, each side from
#    its own tree's copy of the tutorial: the solver's wall time on the real particle mix.
#    WCSPH_BENCH_TUTORIAL_SCHEMES appends one sphSchemes line to the current side only.
#
# Environment: WCSPH_BENCH_ROUNDS (5), WCSPH_BENCH_BUILD, WCSPH_BENCH_CMAKE_ARGS, JOBS,
# KEEP_WORKTREE=1 (keep the temporary worktree for a rerun or a look), WCSPH_BENCH_PROGRAMS
# (the benchmark programs to run, e.g. "StepBench"; "none": only the tutorial).
set -euo pipefail

if [ $# -lt 1 ] || [ "$1" = "-h" ] || [ "$1" = "--help" ]; then
    sed -n '2,30p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'
    exit 2
fi
rev=$1
shift

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${WCSPH_BENCH_BUILD:-$root/build-bench}
rounds=${WCSPH_BENCH_ROUNDS:-5}
jobs=${JOBS:-$(nproc)}

old=$(git -C "$root" rev-parse --verify --quiet "$rev^{commit}") || {
    echo "compare.sh: '$rev' is not a commit of $root" >&2
    exit 2
}
short=$(git -C "$root" rev-parse --short "$old")

tmp=$(mktemp -d /tmp/wcsph-bench-compare-XXXXXX)
cleanup() {
    if [ "${KEEP_WORKTREE:-0}" = 1 ]; then
        echo "kept worktree $tmp/tree"
        return
    fi
    git -C "$root" worktree remove --force "$tmp/tree" > /dev/null 2>&1 || true
    git -C "$root" worktree prune > /dev/null 2>&1 || true
    rm -rf "$tmp"
}
trap cleanup EXIT

# configure_and_build <source> <build> <label>: 0 if the benchmarks were built, 1 if the tree
# has none (no bench/), exits on a build failure.
configure_and_build() {
    local src=$1 bld=$2 label=$3
    if [ ! -f "$src/bench/CMakeLists.txt" ]; then
        echo "== $label: no bench/ in this tree"
        return 1
    fi
    echo "== $label: build the benchmarks in $bld"
    mkdir -p "$bld"
    # shellcheck disable=SC2086
    if ! cmake -S "$src" -B "$bld" -DCMAKE_BUILD_TYPE=Release -DWCSPH_BUILD_TESTS=OFF \
        -DWCSPH_BUILD_BENCH=ON ${WCSPH_BENCH_CMAKE_ARGS:-} > "$bld/configure.log" 2>&1; then
        cat "$bld/configure.log"
        echo "compare.sh: CMake configure of $label failed" >&2
        exit 1
    fi
    if ! cmake --build "$bld" -j"$jobs" --target wcsph_benchmarks; then
        echo "compare.sh: building the benchmarks of $label failed" >&2
        exit 1
    fi
    if [ -n "$tutorial" ]; then
        if ! cmake --build "$bld" -j"$jobs" --target wcsphFoam jumpGenerate; then
            echo "compare.sh: building the applications of $label failed" >&2
            exit 1
        fi
        mkdir -p "$bld/tutorialBin"
        local app exe
        for app in wcsphFoam jumpGenerate; do
            exe=$(find "$bld/applications" -name "$app" -type f -perm -u+x | head -1)
            ln -sf "$exe" "$bld/tutorialBin/$app"
        done
    fi
}
tutorial=${WCSPH_BENCH_TUTORIAL:-}

git -C "$root" worktree add --detach "$tmp/tree" "$old" > /dev/null
oldBuild=$tmp/build
newBuild=$build
haveOld=1
configure_and_build "$tmp/tree" "$oldBuild" "old ($short)" || haveOld=0
configure_and_build "$root" "$newBuild" "current tree" || {
    echo "compare.sh: the current tree has no benchmarks" >&2
    exit 1
}

programs() { # the benchmark programs of a build folder, by name
    local d=$1/bench
    [ -d "$d" ] || return 0
    if [ -n "${WCSPH_BENCH_PROGRAMS:-}" ]; then
        local p
        for p in $WCSPH_BENCH_PROGRAMS; do
            [ "$p" = none ] || [ ! -x "$d/$p" ] || echo "$p"
        done
        return 0
    fi
    for exe in "$d"/*Bench; do
        [ -x "$exe" ] && basename "$exe"
    done
    return 0
}
names=$(
    programs "$newBuild"
    if [ $haveOld = 1 ]; then programs "$oldBuild"; fi
)
names=$(echo "$names" | sort -u)

out="$newBuild/compare/$(date +%Y%m%d-%H%M%S)-$short"
mkdir -p "$out"
for ((r = 1; r <= rounds; ++r)); do
    for name in $names; do
        for side in old new; do
            if [ $side = old ]; then exe=$oldBuild/bench/$name; else exe=$newBuild/bench/$name; fi
            [ -x "$exe" ] || continue
            echo "== round $r/$rounds: $side $name"
            "$exe" --benchmark_repetitions=1 --benchmark_out="$out/$side-$name-$r.json" \
                --benchmark_out_format=json "$@" > /dev/null 2>> "$out/stderr.log"
        done
    done
    if [ -n "$tutorial" ]; then
        for side in old new; do
            if [ $side = old ]; then
                [ $haveOld = 1 ] || continue
                tree=$tmp/tree bld=$oldBuild extra=
            else
                tree=$root bld=$newBuild extra=${WCSPH_BENCH_TUTORIAL_SCHEMES:-}
            fi
            echo "== round $r/$rounds: $side tutorial $tutorial"
            bash "$root/bench/tutorialBench.sh" "$tree/$tutorial" "$bld/tutorialBin" \
                "${WCSPH_BENCH_TUTORIAL_END:-2}" "${WCSPH_BENCH_THREADS:-$(nproc)}" "$extra" \
                | tee -a "$out/$side-tutorial.txt"
        done
    fi
done

python3 - "$out" "$short" <<'EOF'
import glob, json, os, statistics, sys

out, rev = sys.argv[1], sys.argv[2]
scale = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}
times = {"old": {}, "new": {}}
for path in sorted(glob.glob(os.path.join(out, "*.json"))):
    side = os.path.basename(path).split("-", 1)[0]
    # A program whose benchmarks are all filtered out (--benchmark_filter) leaves an empty
    # file: skip it.
    try:
        with open(path) as f:
            data = json.load(f)
    except (OSError, ValueError):
        continue
    for b in data.get("benchmarks", []):
        if b.get("run_type", "iteration") != "iteration" or b.get("error_occurred"):
            continue
        ns = b["real_time"] * scale[b.get("time_unit", "ns")]
        times[side].setdefault(b["run_name"] if "run_name" in b else b["name"], []).append(ns)

def fmt(ns):
    for unit, f in (("s", 1e9), ("ms", 1e6), ("us", 1e3)):
        if ns >= f:
            return "%.4g %s" % (ns / f, unit)
    return "%.4g ns" % ns

names = sorted(set(times["old"]) | set(times["new"]))
width = max([len(n) for n in names] + [9])
print()
print("%-*s  %14s  %12s  %17s" % (width, "benchmark", "old " + rev, "current", "current/old"))
for n in names:
    o, c = times["old"].get(n), times["new"].get(n)
    mo = statistics.median(o) if o else None
    mc = statistics.median(c) if c else None
    if mo is None:
        print("%-*s  %14s  %12s  %17s" % (width, n, "absent", fmt(mc), "absent in " + rev))
    elif mc is None:
        print("%-*s  %14s  %12s  %17s" % (width, n, fmt(mo), "absent", "removed"))
    else:
        print("%-*s  %14s  %12s  %17.3f" % (width, n, fmt(mo), fmt(mc), mc / mo))
print("\nmedian wall time over %d rounds per side; JSON in %s"
      % (max([len(v) for s in times.values() for v in s.values()] + [0]), out))

# The tutorial runs (WCSPH_BENCH_TUTORIAL): wall time of wcsphFoam, per side.
tut = {}
for side in ("old", "new"):
    path = os.path.join(out, side + "-tutorial.txt")
    if os.path.exists(path):
        with open(path) as f:
            words = [l.split() for l in f if l.startswith("tutorial ")]
        tut[side] = [float(w[w.index("wall") + 1]) for w in words]
if tut:
    print("\ntutorial %s: wcsphFoam wall time, median (all rounds)" % os.environ.get("WCSPH_BENCH_TUTORIAL", ""))
    for side in ("old", "new"):
        if side in tut:
            print("  %-7s %8.1f s   (%s)" % ("old " + rev if side == "old" else "current",
                  statistics.median(tut[side]), " ".join("%.1f" % t for t in tut[side])))
    if "old" in tut and "new" in tut:
        print("  old/current: %.2f times faster" % (statistics.median(tut["old"]) / statistics.median(tut["new"])))
EOF
