#!/usr/bin/env bash
# Case test: determinism. Two runs of the same case with the same thread count give
# bitwise identical time folders; and, since every loop of the scheme is in gather form
# (each particle sums over its own neighbours in a fixed order and writes only itself),
# runs with 1 and 2 threads (and 3, oversubscribed) must agree bitwise too. Cases: the
# tiny channel of test/broken/base (700 particles: the scheme runs its loops serially
# below 2048 particles) and the fullJump tutorial at dx = 4 mm (2900 particles: parallel
# loops, buffers active).
#   solverDeterminism.sh JUMPGENERATE WCSPHFOAM PROJECT_DIR
. "$(dirname "${BASH_SOURCE[0]}")/solverCommon.sh"
jumpGenerate="${1:?jumpGenerate binary}"
wcsphFoam="${2:?wcsphFoam binary}"
project="${3:?project folder}"

# compareRuns NAME SOURCE T EDITS
compareRuns() {
    local name="$1" src="$2" T="$3" edit="$4" ref="$tmpDir/$1.ref"
    makeCase "$src" "$ref"
    local a="$ref"
    setEntry "$a/system/controlDict" startFrom latestTime
    setEntry "$a/system/controlDict" endTime "$T"
    setEntry "$a/system/controlDict" writeInterval "$T"
    setEntry "$a/system/controlDict" writeFormat binary
    eval "$edit"
    generate "$ref"
    for run in 2a 2b 1 3; do
        cp -r "$ref" "$tmpDir/$name.$run"
    done
    for run in 2a 2b 1 3; do
        solve "$tmpDir/$name.$run" -threads "${run%[ab]}"
        grep -q "threads ${run%[ab]}" "$tmpDir/$name.$run/log.wcsphFoam" ||
            fail "$name: -threads ${run%[ab]} not used"
    done
    sameFields "$tmpDir/$name.2a" "$tmpDir/$name.2b" "$T" ||
        fail "$name: two runs with 2 threads differ"
    sameFields "$tmpDir/$name.2a" "$tmpDir/$name.1" "$T" ||
        fail "$name: 1 and 2 threads differ"
    sameFields "$tmpDir/$name.2a" "$tmpDir/$name.3" "$T" ||
        fail "$name: 2 and 3 threads differ"
    echo "ok: $name: 0 -> $T bitwise identical with 2, 2, 1 and 3 threads" \
         "($(fieldCount "$tmpDir/$name.1/$T/particles/positions") particles)"
}

compareRuns channel channel 0.02 ':'
compareRuns fullJump "$project/tutorials/hydraulicJump/fullJump" 0.01 \
    'setEntry "$a/system/jumpGenerateDict" dx 0.004'
echo "PASS: deterministic, and independent of the thread count"
