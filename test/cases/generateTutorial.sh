#!/usr/bin/env bash
# Case test: jumpGenerate on a copy of a tutorial.
#   generateTutorial.sh JUMPGENERATE TUTORIAL_DIR
# Checks: exit 0, 'End' in the log, 0/particles/* and 0/uniform/time present,
# constant/particleProperties complete and consistent, no warning for a tutorial, a second
# run refuses to overwrite 0/ (naming -overwrite) and leaves it intact, -overwrite works.
. "$(dirname "${BASH_SOURCE[0]}")/generateCommon.sh"
jumpGenerate="${1:?jumpGenerate binary}"
tutorial="${2:?tutorial folder}"

c="$tmpDir/case"
copyCase "$tutorial" "$c"
"$jumpGenerate" -case "$c" > "$tmpDir/log.1" 2>&1 || { cat "$tmpDir/log.1"; fail "exit status $?"; }
checkGenerated "$c" "$tmpDir/log.1"
if grep -q 'Warning' "$tmpDir/log.1"; then
    cat "$tmpDir/log.1"
    fail "warning printed for the tutorial $(basename "$tutorial")"
fi

before="$(cksum < "$c/0/particles/positions")"
if "$jumpGenerate" -case "$c" > "$tmpDir/log.2" 2>&1; then
    fail "second run without -overwrite succeeded"
fi
grep -q -- '-overwrite' "$tmpDir/log.2" || { cat "$tmpDir/log.2"; fail "no mention of -overwrite"; }
[ "$(cksum < "$c/0/particles/positions")" = "$before" ] || fail "0/ changed by a refused run"

"$jumpGenerate" -case "$c" -overwrite > "$tmpDir/log.3" 2>&1 ||
    { cat "$tmpDir/log.3"; fail "-overwrite failed"; }
checkGenerated "$c" "$tmpDir/log.3"
# Deterministic: the same input gives the same files.
[ "$(cksum < "$c/0/particles/positions")" = "$before" ] || fail "a rerun gave different positions"
echo "PASS: jumpGenerate on $(basename "$tutorial")"
