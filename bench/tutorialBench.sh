#!/bin/bash
# bench/tutorialBench.sh: one timed run of a tutorial's first seconds, the real particle mix
# of a jump (bed ghosts, inflow and outflow buffers, the jump forming), through the real
# applications.
#
#   bench/tutorialBench.sh <tutorial dir> <bin dir> [endTime [threads [sphSchemes line]]]
#   bench/tutorialBench.sh tutorials/hydraulicJump/fullJump build/bin 2 2
#
# Copies the tutorial to a temporary folder, sets endTime (default 2 s), runs jumpGenerate
# and then wcsphFoam (OMP_NUM_THREADS = threads, default all cores) from <bin dir>, and prints
# one line:
#   tutorial <name> endTime <s> threads <n> wall <s> steps <n> particleSteps/s <rate>
# with the wall time of wcsphFoam alone (set-up excluded) and the figures of its summary.
# An extra sphSchemes line (e.g. 'pairPrecision double;') is appended when given. The
# temporary case is removed unless KEEP_CASE=1. bench/compare.sh runs it for two builds,
# interleaved (WCSPH_BENCH_TUTORIAL).
set -euo pipefail
if [ $# -lt 2 ]; then
    sed -n '2,16p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'
    exit 2
fi
src=$1
bin=$2
endTime=${3:-2}
threads=${4:-$(nproc)}
extra=${5:-}
for app in jumpGenerate wcsphFoam; do
    [ -x "$bin/$app" ] || { echo "tutorialBench.sh: no $bin/$app" >&2; exit 2; }
done
[ -f "$src/system/controlDict" ] || { echo "tutorialBench.sh: $src is not a case" >&2; exit 2; }
tmp=$(mktemp -d /tmp/wcsph-tutorial-bench-XXXXXX)
[ "${KEEP_CASE:-0}" = 1 ] || trap 'rm -rf "$tmp"' EXIT
cp -r "$src" "$tmp/case"
cd "$tmp/case"
sed -i "s/^endTime .*/endTime         $endTime;/" system/controlDict
sed -i "s/^writeInterval .*/writeInterval   $endTime;/" system/controlDict
[ -z "$extra" ] || echo "$extra" >> system/sphSchemes
"$bin/jumpGenerate" > log.jumpGenerate 2>&1 || { cat log.jumpGenerate >&2; exit 1; }
start=$(date +%s.%N)
OMP_NUM_THREADS=$threads "$bin/wcsphFoam" > log.wcsphFoam 2>&1 || { tail -20 log.wcsphFoam >&2; exit 1; }
end=$(date +%s.%N)
steps=$(sed -n 's/^ *steps \([0-9]*\),.*/\1/p' log.wcsphFoam | tail -1)
rate=$(sed -n 's/.*, \([0-9.e+]*\) particle-steps\/s,.*/\1/p' log.wcsphFoam | tail -1)
wall=$(python3 -c "print('%.2f' % ($end - $start))")
echo "tutorial $(basename "$src") endTime $endTime threads $threads wall $wall steps $steps particleSteps/s $rate"
[ "${KEEP_CASE:-0}" != 1 ] || echo "case kept in $tmp/case" >&2
