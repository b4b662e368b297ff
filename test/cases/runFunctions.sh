#!/usr/bin/env bash
# Script test of etc/RunFunctions: foamDictValue (comments, sub-dictionaries, the FoamFile
# header), the wall-time estimate from a hand-made case (numbers worked out below), the
# start time, a fixed or capped step, shifting, the thread count, printReport, in a folder
# whose name holds spaces.
#   runFunctions.sh PROJECT_DIR
set -u
project="${1:?project folder}"
tmpDir="$(mktemp -d "${TMPDIR:-/tmp}/wcsph-run functions.XXXXXX")"
trap 'rm -rf "$tmpDir"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
expect() { # expect WHAT GOT WANTED
    [ "$2" = "$3" ] || fail "$1: got '$2', expected '$3'"
}

# A stand-in project: the real RunFunctions and bashrc, a throughput file of round numbers.
mkdir -p "$tmpDir/project/etc" "$tmpDir/project/bin"
cp "$project/etc/bashrc" "$project/etc/RunFunctions" "$tmpDir/project/etc/"
cat > "$tmpDir/project/etc/throughput" <<'TP'
particleStepsPerThread 1e6;   // round numbers for the test
shiftingCost 1.5;
shiftingBandCost 1.2;
TP
export WCSPH_PROJECT_DIR="$tmpDir/project"
. "$WCSPH_PROJECT_DIR/etc/RunFunctions" || fail "sourcing RunFunctions"

c="$tmpDir/my case"
mkdir -p "$c/system" "$c/constant" "$c/0"
cat > "$c/constant/particleProperties" <<'PP'
/*--------------------------------*- C++ -*----------------------------------*\
| banner: fluid 99; c0 99;                                                    |
\*---------------------------------------------------------------------------*/
FoamFile { version 2.0; format ascii; class dictionary; object particleProperties; }
dx              0.001;
c0              10;   // m/s; fluid 7; in a comment
/* block
   comment: dx 5; */
inflow
{
    velocity    0.5;
    depth       0.01;
}
particles
{
    wall            300;
    fluid           1000;
    total           1300;
}
PP
cat > "$c/system/sphSchemes" <<'SS'
hByDx 1.5;
cfl   0.25;
viscosity { alpha 0.02; }
SS
cat > "$c/system/controlDict" <<'CD'
application wcsphFoam;
startFrom   latestTime;
endTime     1;
CD

# ---- foamDictValue ----
P="$c/constant/particleProperties"
expect "dx" "$(foamDictValue "$P" dx)" 0.001
expect "c0 (comment after it)" "$(foamDictValue "$P" c0)" 10
expect "sub-dictionary entry" "$(foamDictValue "$P" particles/fluid)" 1000
expect "inflow/depth" "$(foamDictValue "$P" inflow/depth)" 0.01
expect "FoamFile/object (one-line sub-dictionary)" "$(foamDictValue "$P" FoamFile/object)" particleProperties
expect "one-line sub-dictionary" "$(foamDictValue "$c/system/sphSchemes" viscosity/alpha)" 0.02
foamDictValue "$P" fluid > /dev/null && fail "a sub-dictionary entry found at the top level"
foamDictValue "$P" velocity > /dev/null && fail "inflow/velocity found as a top-level entry"
foamDictValue "$P" nothing > /dev/null && fail "a missing entry found"
foamDictValue "$c/none" dx > /dev/null 2>&1 && fail "a missing file gave a value"

# ---- the estimate ----
# dt = cfl hByDx dx / c0 = 0.25 * 1.5 * 0.001 / 10 = 3.75e-5 s; 1 s: 26667 steps;
# 1000 x 26666.7 particle-steps at 1e6 per thread on 2 threads: 13.3 s.
export OMP_NUM_THREADS=2
expect "estimate" "$(wallTimeSeconds "$c")" "13 1000 26667 2e6 2 1"
out="$(estimateWallTime "$c")"
echo "$out" | grep -qx "expected wall time: about 13 s (1000 particles, 26667 steps, measured 2e6 particle-steps/s on 2 threads)" ||
    fail "estimateWallTime printed: $out"
OMP_NUM_THREADS=1 expect "1 thread" "$(OMP_NUM_THREADS=1 wallTimeSeconds "$c")" "27 1000 26667 1e6 1 1"
(OMP_NUM_THREADS=1 estimateWallTime "$c") | grep -q "on 1 thread)" || fail "'1 thread' wording"
# From the case folder itself.
expect "default case ." "$(cd "$c" && wallTimeSeconds)" "13 1000 26667 2e6 2 1"
# maxCo in controlDict is the CFL the solver uses: 0.5 halves the steps.
echo "maxCo 0.5;" >> "$c/system/controlDict"
expect "maxCo" "$(wallTimeSeconds "$c")" "7 1000 13333 2e6 2 1"
sed -i '/^maxCo/d' "$c/system/controlDict"
# startFrom latestTime continues from the newest time folder: half of the run is left.
mkdir "$c/0.5" "$c/0.25"
expect "latestTime" "$(wallTimeSeconds "$c")" "7 1000 13333 2e6 2 1"
expect "-all: the whole run" "$(wallTimeSeconds -all "$c")" "13 1000 26667 2e6 2 1"
sed -i 's/latestTime/firstTime/' "$c/system/controlDict"
expect "firstTime" "$(wallTimeSeconds "$c")" "13 1000 26667 2e6 2 1"
sed -i 's/firstTime/startTime/' "$c/system/controlDict"
echo "startTime 0.75;" >> "$c/system/controlDict"
expect "startTime" "$(wallTimeSeconds "$c")" "3 1000 6667 2e6 2 1"
rmdir "$c/0.5" "$c/0.25"
sed -i '/^startTime/d; s/startFrom   startTime/startFrom   latestTime/' "$c/system/controlDict"
# A fixed step (adjustTimeStep no): deltaT; a cap (maxDeltaT) below the CFL step.
printf 'adjustTimeStep no;\ndeltaT 1e-4;\n' >> "$c/system/controlDict"
expect "fixed deltaT" "$(wallTimeSeconds "$c")" "5 1000 10000 2e6 2 1"
sed -i '/^adjustTimeStep/d; /^deltaT/d' "$c/system/controlDict"
echo "maxDeltaT 1e-5;" >> "$c/system/controlDict"
expect "maxDeltaT" "$(wallTimeSeconds "$c")" "50 1000 100000 2e6 2 1"
sed -i '/^maxDeltaT/d' "$c/system/controlDict"
# Particle shifting costs shiftingCost (1.5 here) per step; 'none' costs nothing.
echo "shifting { type sun2017; }" >> "$c/system/sphSchemes"
expect "shifting" "$(wallTimeSeconds "$c")" "20 1000 26667 2e6 2 1.5"
estimateWallTime "$c" | grep -q "particle shifting on" || fail "no shifting note"
# On a wall band only, shiftingBandCost (1.2); wallBand 0 is the whole water again.
sed -i 's/shifting { type sun2017; }/shifting { type sun2017; wallBand 1.5; }/' "$c/system/sphSchemes"
expect "shifting wallBand" "$(wallTimeSeconds "$c")" "16 1000 26667 2e6 2 1.2"
sed -i 's/wallBand 1.5;/wallBand 0;/' "$c/system/sphSchemes"
expect "shifting wallBand 0" "$(wallTimeSeconds "$c")" "20 1000 26667 2e6 2 1.5"
sed -i 's/sun2017/none/' "$c/system/sphSchemes"
expect "shifting none" "$(wallTimeSeconds "$c")" "13 1000 26667 2e6 2 1"
# Longer runs read in minutes, hours, days.
sed -i 's/^endTime     1;/endTime     100;/' "$c/system/controlDict"
estimateWallTime "$c" | grep -q "^expected wall time: about 22 min " || fail "minutes: $(estimateWallTime "$c")"
sed -i 's/^endTime     100;/endTime     1e4;/' "$c/system/controlDict"
estimateWallTime "$c" | grep -q "^expected wall time: about 37.0 h " || fail "hours: $(estimateWallTime "$c")"
sed -i 's/^endTime     1e4;/endTime     1e5;/' "$c/system/controlDict"
estimateWallTime "$c" | grep -q "^expected wall time: about 15 days " || fail "days: $(estimateWallTime "$c")"
# Without particleProperties (jumpGenerate not run): status 1 and a reason, no estimate.
rm "$c/constant/particleProperties"
estimateWallTime "$c" > "$tmpDir/out" 2> "$tmpDir/err" && fail "an estimate without particleProperties"
grep -q "run jumpGenerate first" "$tmpDir/err" || fail "no reason: $(cat "$tmpDir/err")"
[ -s "$tmpDir/out" ] && fail "printed an estimate without particleProperties"

# ---- printReport: once, and not at all under WCSPH_NO_REPORT=1 ----
mkdir -p "$c/postProcessing/jumpSample"
echo "REPORT LINE" > "$c/postProcessing/jumpSample/report.dat"
expect "printReport" "$(cd "$c" && printReport "a note")" "REPORT LINE
a note"
expect "WCSPH_NO_REPORT" "$(cd "$c" && WCSPH_NO_REPORT=1 printReport "a note")" ""
echo "PASS: etc/RunFunctions"
