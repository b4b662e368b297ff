#!/usr/bin/env bash
# Case test: exact restart. A run from 0 to T and a run from 0 to T/2 restarted to T
# (startFrom latestTime) give bitwise identical fields at T: every file of T/particles,
# the values of T/uniform/time and T/uniform/buffers.
#   solverRestart.sh JUMPGENERATE WCSPHFOAM PROJECT_DIR
# Cases: the tiny tank of test/broken/base (binary, and ascii with writePrecision 17, which
# round-trips doubles exactly), and tutorials/hydraulicJump/fullJump at dx = 4 mm (inflow
# and outflow buffers: particles are created, converted and removed across the restart).
. "$(dirname "${BASH_SOURCE[0]}")/solverCommon.sh"
jumpGenerate="${1:?jumpGenerate binary}"
wcsphFoam="${2:?wcsphFoam binary}"
project="${3:?project folder}"

# restartPair NAME SOURCE T EDITS: build two copies, run them, compare at T.
restartPair() {
    local name="$1" src="$2" T="$3" edit="$4" half
    half="$(awk -v t="$T" 'BEGIN { printf "%.10g", t / 2 }')"
    local a="$tmpDir/$name.whole" b="$tmpDir/$name.restart"
    makeCase "$src" "$a"
    setEntry "$a/system/controlDict" startFrom latestTime
    setEntry "$a/system/controlDict" endTime "$T"
    setEntry "$a/system/controlDict" writeInterval "$half"
    setEntry "$a/system/controlDict" writeControl adjustableRunTime
    setEntry "$a/system/controlDict" purgeWrite 0
    eval "$edit"
    generate "$a"
    cp -r "$a" "$b"

    solve "$a"
    setEntry "$b/system/controlDict" endTime "$half"
    solve "$b"
    [ "$(latestTime "$b")" = "$half" ] || fail "$name: first leg ended at $(latestTime "$b")"
    setEntry "$b/system/controlDict" endTime "$T"
    solve "$b"
    grep -q "Reading particles from $half/particles" "$b/log.wcsphFoam" ||
        fail "$name: the second leg did not start from $half"
    [ "$(latestTime "$a")" = "$T" ] && [ "$(latestTime "$b")" = "$T" ] ||
        fail "$name: runs ended at $(latestTime "$a") and $(latestTime "$b"), not $T"
    # The restart folder itself must equal the uninterrupted run's write at T/2.
    sameFields "$a" "$b" "$half" || fail "$name: time $half differs"
    grep -q "^Time = $T\$" "$b/log.wcsphFoam" || fail "$name: the second leg did not write $T"
    if [ -n "${rtol:-}" ]; then
        # ascii with fewer than 17 digits: the restart starts from rounded values.
        closeFields "$a" "$b" "$T" "$rtol" ||
            fail "$name: the restarted run differs by more than $rtol (relative) at $T"
        echo "ok: $name: 0 -> $T equals 0 -> $half -> $T to $rtol (relative to each field's" \
             "largest value)"
        return 0
    fi
    if ! sameFields "$a" "$b" "$T"; then
        fail "$name: the restarted run differs from the uninterrupted one at $T"
    fi
    echo "ok: $name: 0 -> $T equals 0 -> $half -> $T bitwise" \
         "($(fieldCount "$a/$T/particles/positions") particles)"
}

restartPair tankBinary tank 0.05 'setEntry "$a/system/controlDict" writeFormat binary'
restartPair tankAscii17 tank 0.05 \
    'setEntry "$a/system/controlDict" writeFormat ascii;
     setEntry "$a/system/controlDict" writePrecision 17'
# writePrecision 8: the second leg starts from values rounded to 8 digits, which the stiff
# weakly-compressible dynamics amplify (the tank's velocities are noise of a few mm/s):
# measured, the fields at T agree to about 5e-6 of each field's largest value (U), 1e-9
# (positions). The bound 1e-4 leaves margin; a state missing from the time folder would
# not stay within it. (With writePrecision 17 the ascii restart is bitwise, above.)
rtol=1e-4 restartPair tankAscii8 tank 0.05 \
    'setEntry "$a/system/controlDict" writeFormat ascii;
     setEntry "$a/system/controlDict" writePrecision 8'
restartPair channelBinary channel 0.04 'setEntry "$a/system/controlDict" writeFormat binary'
restartPair fullJump "$project/tutorials/hydraulicJump/fullJump" 0.03 \
    'setEntry "$a/system/jumpGenerateDict" dx 0.004;
     setEntry "$a/system/controlDict" writeFormat binary'
echo "PASS: exact restart"
