#!/usr/bin/env bash
# Case test: a tutorial's 'Allrun -test' and 'Allclean' with only jumpGenerate installed, in a
# copy of the tutorial and a stand-in project folder (etc/ copied, bin/ holding jumpGenerate).
# Checks that the -test edits reach jumpGenerate, that the dictionaries are put back, that a
# second Allrun does not rerun, and that Allclean removes the outputs but not the dictionaries.
#   generateAllrun.sh JUMPGENERATE PROJECT_DIR TUTORIAL_DIR TEST_DX
. "$(dirname "${BASH_SOURCE[0]}")/generateCommon.sh"
jumpGenerate="${1:?jumpGenerate binary}"
project="${2:?project folder}"
tutorial="${3:?tutorial folder}"
testDx="${4:?dx of -test}"

mkdir -p "$tmpDir/project/etc" "$tmpDir/project/bin"
cp "$project/etc/bashrc" "$project/etc/RunFunctions" "$project/etc/throughput" "$tmpDir/project/etc/"
ln -s "$(readlink -f "$jumpGenerate")" "$tmpDir/project/bin/jumpGenerate"
export WCSPH_PROJECT_DIR="$tmpDir/project"
export PATH="/usr/bin:/bin"
c="$tmpDir/case"
copyCase "$tutorial" "$c"
cp "$c/system/jumpGenerateDict" "$tmpDir/jumpGenerateDict.pristine"
cp "$c/system/controlDict" "$tmpDir/controlDict.pristine"

if ! "$c/Allrun" -test > "$tmpDir/allrun.log" 2>&1; then
    cat "$tmpDir/allrun.log"
    fail "Allrun -test failed"
fi
fluid="$(awk '/^particles/,/}/ { if ($1 == "fluid") { sub(/;/, "", $2); print $2 } }' "$c/constant/particleProperties")"
grep -Eq "^expected wall time: about [0-9.]+ (s|min|h|days) \($fluid particles, [0-9]+ steps, measured " \
    "$tmpDir/allrun.log" || { cat "$tmpDir/allrun.log"; fail "no expected wall time printed"; }
grep -q 'not built yet' "$tmpDir/allrun.log" ||
    { cat "$tmpDir/allrun.log"; fail "no 'not built yet' note"; }
checkGenerated "$c" "$c/log.jumpGenerate"
grep -Eq "^dx[[:space:]]+$testDx;" "$c/constant/particleProperties" ||
    fail "particleProperties does not have the -test dx $testDx"
cmp -s "$c/system/jumpGenerateDict" "$tmpDir/jumpGenerateDict.pristine" ||
    fail "system/jumpGenerateDict not restored after -test"
cmp -s "$c/system/controlDict" "$tmpDir/controlDict.pristine" ||
    fail "system/controlDict not restored after -test"
ls "$c/system" | grep -q '\.orig$' && fail "*.orig left in system/"

"$c/Allrun" -test > "$tmpDir/allrun2.log" 2>&1 || fail "second Allrun failed"
grep -q "jumpGenerate already run on" "$tmpDir/allrun2.log" ||
    { cat "$tmpDir/allrun2.log"; fail "second Allrun ran jumpGenerate again"; }

"$c/Allclean" > /dev/null 2>&1 || fail "Allclean failed"
[ ! -e "$c/0" ] || fail "Allclean left 0/"
[ ! -e "$c/constant/particleProperties" ] || fail "Allclean left particleProperties"
ls "$c" | grep -q '^log\.' && fail "Allclean left logs"
[ -f "$c/system/jumpGenerateDict" ] && [ -f "$c/constant/physicalProperties" ] ||
    fail "Allclean removed dictionaries"
echo "PASS: Allrun -test / Allclean of $(basename "$tutorial")"
