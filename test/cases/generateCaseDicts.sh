#!/usr/bin/env bash
# Case test: the commented default dictionaries of etc/caseDicts form a valid channel case.
#   generateCaseDicts.sh JUMPGENERATE PROJECT_DIR
. "$(dirname "${BASH_SOURCE[0]}")/generateCommon.sh"
jumpGenerate="${1:?jumpGenerate binary}"
dicts="${2:?project folder}/etc/caseDicts"

c="$tmpDir/case"
mkdir -p "$c/system" "$c/constant"
cp "$dicts/controlDict" "$dicts/sphSchemes" "$dicts/jumpGenerateDict" "$dicts/jumpSampleDict" \
    "$c/system/"
cp "$dicts/physicalProperties" "$c/constant/"
"$jumpGenerate" -case "$c" > "$tmpDir/log" 2>&1 || { cat "$tmpDir/log"; fail "exit status"; }
checkGenerated "$c" "$tmpDir/log"
echo "PASS: etc/caseDicts"
