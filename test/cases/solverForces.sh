#!/usr/bin/env bash
# Case test: the forces function object (doc/forces.md) on tutorials/validation/slopingTank
# at dx = 5 mm. The walls together carry the weight of the water (within 2 %) and no net
# horizontal force; the block carries the water above it; a restart from an earlier time
# writes a new <start>/force.dat and drops the later rows of the older file, so that no
# time appears twice; a parallel run (when MPI is built) writes the same rows as the serial.
#   solverForces.sh JUMPGENERATE WCSPHFOAM PROJECT_DIR [DECOMPOSEPAR] (given when MPI is built)
. "$(dirname "${BASH_SOURCE[0]}")/solverCommon.sh"
jumpGenerate="${1:?jumpGenerate binary}"
wcsphFoam="${2:?wcsphFoam binary}"
project="${3:?project folder}"

c="$tmpDir/tank"
makeCase "$project/tutorials/validation/slopingTank" "$c"
setEntry "$c/system/jumpGenerateDict" dx 0.005
setEntry "$c/system/controlDict" endTime 0.1
setEntry "$c/system/controlDict" writeInterval 0.05
setEntry "$c/system/controlDict" startFrom latestTime
sed -i '/^functions/,/^}/d' "$c/system/controlDict" # the tutorial's own, replaced
cat >> "$c/system/controlDict" <<'EOF'
functions
{
    all   { type forces; patches (bed leftWall rightWall block); writeControl timeStep; writeInterval 10; }
    block { type forces; patches (block); writeControl writeTime; }
    other { type probes; }
}
EOF
generate "$c"
solve "$c"
grep -q "function other (type probes) is not a function wcsphFoam runs: ignored" \
    "$c/log.wcsphFoam" || fail "the unknown function type was not named in the log"
f="$c/postProcessing/all/0/force.dat"
[ -f "$f" ] || fail "no $f"
head -2 "$f" | grep -q "^# Time total_x total_y total_z pressure_x" || fail "header of $f"

# The weight of the water per metre: fluid count x mass x g (particleProperties counts).
read -r nFluid mass < <(awk '/^ *fluid / { n = $2 } END { print n, 1000 * 0.005 * 0.005 }' \
    "$c/constant/particleProperties")
awk -v w="$(awk -v n="$nFluid" -v m="$mass" 'BEGIN { print n * m * 9.81 }')" '
    !/^#/ && $1 >= 0.05 { fx += $2; fy += $3; n++ }
    END {
        if (n == 0) { print "no rows after 0.05 s"; exit 1 }
        fx /= n; fy /= n
        printf "walls: Fy %.4g N/m against the weight %.4g N/m (%.2f %%), Fx %.3g N/m\n",
               fy, w, 100 * (-fy / w - 1), fx
        if (-fy < 0.98 * w || -fy > 1.02 * w) exit 1
        if (fx > 0.01 * w || fx < -0.01 * w) exit 1
    }' "$f" || fail "the walls do not carry the weight of the water"
# The block: the rows at the write times 0, 0.05 (and not 0.1: sampled before a step).
awk '!/^#/ { n++ } END { exit n == 2 ? 0 : 1 }' "$c/postProcessing/block/0/force.dat" ||
    fail "writeControl writeTime: $(grep -vc '^#' "$c/postProcessing/block/0/force.dat") rows"
awk '!/^#/ && $1 > 0.04 { if ($3 > -0.9 * 9.81 * 1000 * 0.08 * 0.03) exit 1; ok = 1 }
     END { exit ok ? 0 : 1 }' "$c/postProcessing/block/0/force.dat" ||
    fail "the block does not carry the water above it"
echo "ok: the walls carry the weight; the block the water above it"

# Restart from 0.05 (not the latest time): the older file keeps its rows before 0.05 only.
rows0=$(grep -vc '^#' "$f")
setEntry "$c/system/controlDict" startFrom startTime
setEntry "$c/system/controlDict" startTime 0.05
setEntry "$c/system/controlDict" endTime 0.1
solve "$c"
g="$c/postProcessing/all/0.05/force.dat"
[ -f "$g" ] || fail "the restart wrote no $g"
awk '!/^#/ && $1 >= 0.05 - 1e-12 { exit 1 }' "$f" || fail "$f keeps rows at or after 0.05"
first=$(awk '!/^#/ { print $1; exit }' "$g")
awk -v t="$first" 'BEGIN { exit (t == 0.05) ? 0 : 1 }' || fail "the restart's first row is $first"
dups=$(cat "$f" "$g" | awk '!/^#/ { print $1 }' | sort | uniq -d | wc -l)
[ "$dups" = 0 ] || fail "$dups times appear twice over the two files"
echo "ok: restart at 0.05: $(grep -vc '^#' "$f") of $rows0 rows kept before it," \
     "$(grep -vc '^#' "$g") rows after, no time twice"

# Parallel: the same rows as the serial run (same sums, reduced over the processors).
if [ "$#" -ge 4 ] && [ -x "$4" ] && command -v mpirun.openmpi > /dev/null 2>&1; then
    p="$tmpDir/parallel"
    makeCase "$c" "$p"
    cp -r "$c/0" "$p/"
    cp "$c/constant/particleProperties" "$p/constant/"
    setEntry "$p/system/controlDict" startFrom startTime
    setEntry "$p/system/controlDict" startTime 0
    setEntry "$p/system/controlDict" endTime 0.05
    "$4" -case "$p" > "$p/log.decomposePar" 2>&1 || { cat "$p/log.decomposePar"; fail "decomposePar"; }
    OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMP_NUM_THREADS=1 \
        mpirun.openmpi --oversubscribe -np 2 "$wcsphFoam" -case "$p" -parallel \
        > "$p/log.wcsphFoam" 2>&1 || { tail -20 "$p/log.wcsphFoam"; fail "parallel run"; }
    diff <(awk '!/^#/ && $1 < 0.05 - 1e-12 { printf "%.6g %.6g\n", $1, $3 }' "$f") \
         <(awk '!/^#/ && $1 < 0.05 - 1e-12 { printf "%.6g %.6g\n", $1, $3 }' \
               "$p/postProcessing/all/0/force.dat") > /dev/null ||
        fail "the parallel run's forces differ from the serial run's"
    echo "ok: -parallel 2 writes the serial run's forces (6 digits)"
fi
echo "PASS"
