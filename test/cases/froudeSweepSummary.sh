#!/usr/bin/env bash
# Script test of the Froude sweep's summary step (tutorials/hydraulicJump/froudeSweep/
# sweepFunctions) on hand-made cases, no solver: reportValues.dat read by key (any order,
# unknown keys ignored, a missing key or file read as nan, a value with spaces kept as one
# column), the status of each case, the imposed state from particleProperties when the
# report lacks it, the derived ratios, the plots; and the sweepDict checks.
#   froudeSweepSummary.sh PROJECT_DIR
set -u
project="${1:?project folder}"
tmpDir="$(mktemp -d "${TMPDIR:-/tmp}/wcsph-sweep summary.XXXXXX")"
trap '[ -n "${KEEP:-}" ] && echo "kept $tmpDir" || rm -rf "$tmpDir"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

export WCSPH_PROJECT_DIR="$project"
. "$project/etc/RunFunctions" || fail "sourcing RunFunctions"
src="$project/tutorials/hydraulicJump/froudeSweep"
sweep="$tmpDir/my sweep"
mkdir -p "$sweep"
cp -r "$src/system" "$src/template" "$src/sweepFunctions" "$sweep/"
. "$sweep/sweepFunctions" || fail "sourcing sweepFunctions"
readSweep

# Four cases: complete, partial report, diverged, not run.
mkcase() { # NAME FR1
    local c="$sweep/$1"
    mkdir -p "$c/constant" "$c/postProcessing/jumpSample"
    echo "$2" > "$c/.froudeSweepCase"
    cat > "$c/constant/particleProperties" <<PP
c0 10;
dx 0.002;
Fr1 $2;
BelangerDepth 0.0237;
upstream { depth 0.01; velocity 0.6; }
particles { wall 100; fluid 5000; total 5100; }
PP
}
mkcase Fr2.00 2
c="$sweep/Fr2.00"
cat > "$c/postProcessing/jumpSample/reportValues.dat" <<'RV'
caseName Fr2.00
Fr1Measured 1.96
h1Measured 0.0102
h2Measured 0.0240
h2Belanger 0.02372
h2VolumeDepth 0.0230
h2PressureDepth 0.0236
rollerLengthLevel 0.041
rollerLengthVelocity 0.0408
headLossRatioMeasured 0.085
regime full jump
targetsPassed 5
targetsTotal 6
RV
echo "report" > "$c/postProcessing/jumpSample/report.dat"
echo "End" > "$c/log.jumpSample"
cat > "$c/log.wcsphFoam" <<'LOG'
Time = 16
    ExecutionTime = 801.5 s  ClockTime = 810 s
Summary
    steps 270640, deltaT min 4.9e-05 max 6.0e-05
    wall time 812.3 s, 1.87e+06 particle-steps/s, 1e+08 neighbour interactions/s (2 threads)
End
LOG
mkcase Fr4.00 4
c="$sweep/Fr4.00"
# Keys in another order, one unknown key, most keys missing, a nan.
printf 'unknownKey 7\nh2Measured 0.0520\nFr1Measured nan\nh1Measured 0.0100\n' \
    > "$c/postProcessing/jumpSample/reportValues.dat"
echo "report" > "$c/postProcessing/jumpSample/report.dat"
echo "End" > "$c/log.jumpSample"
mkcase Fr6.00 6
mkdir "$sweep/Fr6.00/failed.0.269"
mkcase Fr3.00 3
rm "$sweep/Fr3.00/postProcessing/jumpSample" -r

writeSweepSummary "$sweep/Fr2.00" "$sweep/Fr4.00" "$sweep/Fr6.00" "$sweep/Fr3.00"
out="$sweep/postProcessing/sweepSummary.dat"
[ -f "$out" ] || fail "no sweepSummary.dat"
# cell CASE COLUMN-NAME
cell() {
    local col
    col="$(sweepColumn "$2")" || fail "no column $2"
    awk -v c="$1" -v k="$col" '$1 == c { print $k }' "$out"
}
ncols="$(grep -m1 '^# case ' "$out" | wc -w)"
ncols=$((ncols - 1))
[ "$(grep -vc '^#' "$out")" = 4 ] || fail "not 4 rows: $(cat "$out")"
awk -v n="$ncols" '!/^#/ && NF != n { print "row " $1 " has " NF " columns, not " n; bad = 1 }
    END { exit bad }' "$out" || fail "ragged table"
check() { # CASE COLUMN EXPECTED
    [ "$(cell "$1" "$2")" = "$3" ] || fail "$1 $2: got '$(cell "$1" "$2")', expected '$3'"
}
check Fr2.00 Fr1 2
check Fr2.00 status "done"
check Fr2.00 fluid 5000
check Fr2.00 steps 270640
check Fr2.00 wallTime 812.3
check Fr2.00 cpuTime 801.5
check Fr2.00 Fr1Measured 1.96
check Fr2.00 h2Measured 0.0240
check Fr2.00 regime full_jump
check Fr2.00 targetsPassed 5
check Fr2.00 toeMean nan
check Fr2.00 h2Belanger 0.02372           # the report's value first
check Fr2.00 Fr1Imposed 2                 # from particleProperties
check Fr2.00 h1Imposed 0.01
check Fr2.00 Y 2.35294                    # 0.024 / 0.0102
check Fr2.00 YBelanger 2.31659            # at the measured Fr1 = 1.96
check Fr2.00 LrLevelOverH1 4.01961
check Fr2.00 LrVelocityOverH1 4
check Fr2.00 YVolume 2.2549                # 0.023 / 0.0102
check Fr2.00 YPressure 2.31373             # 0.0236 / 0.0102
check Fr4.00 YPressure nan                # no pressure depth in its report
check Fr4.00 status "done"
check Fr4.00 Fr1Measured nan
check Fr4.00 YBelanger nan
check Fr4.00 Y 5.2
check Fr4.00 h2Belanger 0.0237           # no report value: particleProperties
check Fr4.00 headLossRatioMeasured nan
check Fr4.00 steps nan                    # no solver log
check Fr6.00 status failed
check Fr6.00 h2Measured nan
check Fr3.00 status incomplete
check Fr3.00 Fr1Imposed 3
grep -q unknownKey "$out" && fail "an unknown report key reached the table"
# The estimate column: 5000 fluid particles, c0 10, dx 2 mm, template controlDict and
# sphSchemes (flowThroughs endTime is not set here: the template's 16 s, CFL 0.2, shifting):
# dt = 0.2 (4/3) 0.002 / 10 = 5.333e-5 s, 3e5 steps, 1.5e9 x shiftingBandCost /
# particleStepsPerThread (etc/throughput; the template shifts a wall band only).
cp "$sweep/template/system/controlDict" "$sweep/template/system/sphSchemes" "$sweep/Fr3.00/" 2> /dev/null
mkdir -p "$sweep/Fr3.00/system" && mv "$sweep/Fr3.00/controlDict" "$sweep/Fr3.00/sphSchemes" "$sweep/Fr3.00/system/"
writeSweepSummary "$sweep/Fr3.00"
est="$(cell Fr3.00 estimate)"
awk -v e="$est" -v r="$(foamDictValue "$project/etc/throughput" particleStepsPerThread)" \
    -v s="$(foamDictValue "$project/etc/throughput" shiftingBandCost)" \
    'BEGIN { want = 5000 * 16 / (0.2 * 1.3333333 * 0.002 / 10) * s / r
             exit !(e > 0.999 * want - 1 && e < 1.001 * want + 1) }' ||
    fail "estimate $est s for Fr3.00"

# The plots (when gnuplot is there): three non-empty PNGs, no .tmp left.
writeSweepSummary "$sweep/Fr2.00" "$sweep/Fr4.00" "$sweep/Fr6.00" "$sweep/Fr3.00"
if command -v gnuplot > /dev/null 2>&1; then
    writeSweepPlots > "$tmpDir/plots.log" 2>&1 || fail "writeSweepPlots failed"
    for p in sweep_h2 sweep_rollerLength sweep_headLoss; do
        [ -s "$sweep/postProcessing/$p.png" ] ||
            fail "no $p.png: $(cat "$tmpDir/plots.log" "$sweep/postProcessing/gnuplot.log")"
    done
    ls "$sweep/postProcessing"/*.tmp > /dev/null 2>&1 && fail "a .png.tmp left behind"
else
    echo "note: gnuplot not found, plots not checked"
fi

# sweepDict errors: file, line and keyword, exit 1.
dictError() { # PATCH EXPECTED [-test]
    cp "$src/system/sweepDict" "$sweep/system/sweepDict"
    sed -i -E "$1" "$sweep/system/sweepDict"
    local err
    err="$( (readSweep ${3:-}) 2>&1 > /dev/null)" && fail "no error for '$1'"
    echo "$err" | grep -qF "$2" || fail "for '$1': expected '$2', got: $err"
}
line() { grep -n -m1 "^$1" "$src/system/sweepDict" | cut -d: -f1; }
dictError "s/^Fr1 .*/Fr1 (1.5 0.9 3);/" "system/sweepDict:$(line Fr1): Fr1: 0.9 is not above 1"
dictError "s/^Fr1 .*/Fr1 ();/" "system/sweepDict:$(line Fr1): Fr1: the list is empty"
dictError "s/^Fr1 .*/Fr1 (2 two);/" "Fr1: expected a number, found 'two'"
dictError "s/^h1 .*/h1 -0.01;/" "system/sweepDict:$(line h1): h1: must be greater than 0, found -0.01"
dictError "s/^jumpPosition .*/jumpPosition 1.2;/" "jumpPosition: a fraction of the length, in (0, 1), found 1.2"
dictError "s/^jobs .*/jobs 0;/" "jobs: a whole number above 0"
dictError "s/^h1 /h_1 /" "system/sweepDict:$(line h1): h_1: unknown keyword"
dictError "s#^// endTime      16;#endTime 16;#" "endTime: give endTime or flowThroughs, not both"
dictError "s/^flowThroughs .*//" "flowThroughs: keyword not found"
# Inside test { }: the test block's line.
tl="$(grep -n -m1 '^    endTime' "$src/system/sweepDict" | cut -d: -f1)"
dictError "s/^    endTime .*/    endTime -1;/" "system/sweepDict:$tl: endTime: must be greater than 0" -test
dictError "s/^    jobs .*/    job 2;/" "job: unknown keyword in test" -test
echo "PASS: froudeSweep summary"
