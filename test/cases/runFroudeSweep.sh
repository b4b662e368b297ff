#!/usr/bin/env bash
# Case test: the Froude sweep's 'Allrun -test' (two coarse, short cases) through the real
# applications, in a copy of the tutorial whose path holds a space and a stand-in project
# folder whose bin/ holds the freshly built binaries. Checks: the cases were built from the
# template (upstream by froude, Belanger and continuity downstream, shifting on, alpha by
# Fr1, the tailgate), the
# estimate was printed, jumpGenerate and wcsphFoam ran to 'End', jumpSample wrote
# report.dat, the summary has a row per case, the plots exist; a second Allrun skips the
# finished cases; Allclean removes what the sweep wrote and nothing else.
#   runFroudeSweep.sh PROJECT_DIR TUTORIAL_DIR JUMPGENERATE WCSPHFOAM JUMPSAMPLE
set -u
project="${1:?project folder}"
tutorial="${2:?tutorial folder}"
shift 2
tmpDir=$(mktemp -d)
trap 'rm -rf "$tmpDir"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

mkdir -p "$tmpDir/project/etc" "$tmpDir/project/bin"
cp "$project/etc/bashrc" "$project/etc/RunFunctions" "$project/etc/throughput" "$tmpDir/project/etc/"
for b in "$1" "$2" "$3"; do
    ln -s "$(readlink -f "$b")" "$tmpDir/project/bin/$(basename "$b")"
done
export WCSPH_PROJECT_DIR="$tmpDir/project"
export PATH="$tmpDir/project/bin:/usr/bin:/bin"
unset OMP_NUM_THREADS
s="$tmpDir/a sweep"
cp -r "$tutorial" "$s"
(cd "$s" && ./Allclean > /dev/null 2>&1)

start=$SECONDS
if ! "$s/Allrun" -test > "$tmpDir/allrun.log" 2>&1; then
    cat "$tmpDir/allrun.log"
    for l in "$s"/Fr*/log.*; do echo "== $l"; tail -20 "$l"; done
    fail "Allrun -test failed"
fi
echo "Allrun -test: $((SECONDS - start)) s"
cases=(Fr2.00 Fr4.00)
grep -q "^expected wall time of the sweep: about " "$tmpDir/allrun.log" ||
    { cat "$tmpDir/allrun.log"; fail "no expected wall time of the sweep"; }
for n in "${cases[@]}"; do
    c="$s/$n"
    [ -f "$c/.froudeSweepCase" ] || fail "$n not built"
    fr="${n#Fr}"
    grep -Eq "^[[:space:]]*froude[[:space:]]+${fr%.00};" "$c/system/jumpGenerateDict" ||
        fail "$n: upstream froude not set"
    grep -Eq '^[[:space:]]*(velocity|discharge)[[:space:]]' "$c/system/jumpGenerateDict" &&
        fail "$n: a velocity or discharge beside froude"
    grep -Eq '^dx[[:space:]]+0\.0025;' "$c/system/jumpGenerateDict" || fail "$n: -test dx not set"
    grep -Eq '^endTime[[:space:]]+0\.1;' "$c/system/controlDict" || fail "$n: -test endTime not set"
    grep -q 'type        sun2017;' "$c/system/sphSchemes" || fail "$n: shifting not on"
    # The viscosity by Fr1: sweepDict's strongAlpha (0.1) from strongFroude (2.5) on.
    alpha="$(awk '$1 == "alpha" { v = $2; sub(/;.*/, "", v); print v; exit }' "$c/system/sphSchemes")"
    want=0.02; [ "$n" = Fr4.00 ] && want=0.1
    [ "$alpha" = "$want" ] || fail "$n: alpha $alpha, expected $want"
    grep -q 'tailgate' "$c/constant/particleProperties" || fail "$n: no tailgate"
    # Belanger and continuity downstream: the two depths jumpGenerate prints agree.
    p="$c/constant/particleProperties"
    [ "$(foamDictValue "$p" BelangerDepth)" = "$(foamDictValue "$p" continuityDepth)" ] ||
        fail "$n: downstream state is not the conjugate one"
    grep -q '(from froude' "$c/log.jumpGenerate" || fail "$n: summary lacks '(from froude'"
    grep -q "^expected wall time: about .* particles, " "$c/log.Allrun" || fail "$n: no estimate"
    for app in jumpGenerate wcsphFoam; do
        tail -5 "$c/log.$app" | grep -qx 'End' || { tail -20 "$c/log.$app"; fail "$n: $app did not end"; }
    done
    [ -f "$c/log.jumpSample" ] || fail "$n: no log.jumpSample"
    [ -f "$c/postProcessing/jumpSample/report.dat" ] || fail "$n: no report.dat"
done
sum="$s/postProcessing/sweepSummary.dat"
[ -f "$sum" ] || fail "no sweepSummary.dat"
[ "$(grep -vc '^#' "$sum")" = 2 ] || { cat "$sum"; fail "not one row per case"; }
for n in "${cases[@]}"; do
    awk -v n="$n" '$1 == n && $3 == "done" && $4 > 0 && $5 > 0 && $6 > 0 { ok = 1 } END { exit !ok }' "$sum" ||
        { cat "$sum"; fail "$n: no done row with particles, steps and wall time"; }
done
if command -v gnuplot > /dev/null 2>&1; then
    for p in sweep_h2 sweep_rollerLength sweep_headLoss; do
        [ -s "$s/postProcessing/$p.png" ] || fail "no $p.png"
    done
fi

# Again: nothing to run.
"$s/Allrun" -test > "$tmpDir/allrun2.log" 2>&1 || { cat "$tmpDir/allrun2.log"; fail "second Allrun failed"; }
[ "$(grep -c 'finished before, skipped' "$tmpDir/allrun2.log")" = 2 ] ||
    { cat "$tmpDir/allrun2.log"; fail "second Allrun did not skip both cases"; }

# An interrupted solver run (no final End, the last time folder missing, no report):
# the sweep reruns that case only, continuing from the latest time, and samples it again.
c="$s/Fr2.00"
sed -i '/^End$/d' "$c/log.wcsphFoam"
rm -rf "$c/0.1" "$c/postProcessing/jumpSample/report.dat"
"$s/Allrun" -test > "$tmpDir/allrun3.log" 2>&1 || { cat "$tmpDir/allrun3.log"; fail "third Allrun failed"; }
grep -q 'Fr4.00: finished before, skipped' "$tmpDir/allrun3.log" || fail "Fr4.00 was rerun"
grep -q 'Fr2.00: done' "$tmpDir/allrun3.log" || { cat "$tmpDir/allrun3.log"; fail "Fr2.00 not rerun"; }
compgen -G "$c/log.wcsphFoam.interrupted.*" > /dev/null || fail "the interrupted log was not kept"
tail -5 "$c/log.wcsphFoam" | grep -qx End || fail "the continued run did not end"
grep -q "Starting time loop\|^Time = 0.1$" "$c/log.wcsphFoam" || { tail -30 "$c/log.wcsphFoam"; fail "no time 0.1"; }
grep -q "^Time = 0.05$" "$c/log.wcsphFoam" && fail "the continued run started again from 0"
[ -d "$c/0.1" ] && [ -f "$c/postProcessing/jumpSample/report.dat" ] || fail "Fr2.00 not resampled"

# Allclean: the sweep's cases and outputs go, a folder the user made stays.
mkdir "$s/Fr9.99-mine"
"$s/Allclean" > /dev/null 2>&1 || fail "Allclean failed"
[ -d "$s/Fr9.99-mine" ] || fail "Allclean removed a folder it did not build"
for n in "${cases[@]}" postProcessing; do
    [ ! -e "$s/$n" ] || fail "Allclean left $n"
done
[ -f "$s/system/sweepDict" ] && [ -f "$s/template/system/jumpGenerateDict" ] || fail "Allclean removed inputs"
echo "PASS: froudeSweep Allrun -test"
