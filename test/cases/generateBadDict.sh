#!/usr/bin/env bash
# Case test: broken dictionaries make jumpGenerate fail with file:line: keyword: message
# and write nothing into the case.
#   generateBadDict.sh JUMPGENERATE TUTORIAL_DIR
. "$(dirname "${BASH_SOURCE[0]}")/generateCommon.sh"
jumpGenerate="${1:?jumpGenerate binary}"
tutorial="${2:?tutorial folder}"

# expectError NAME FILE SED-EXPRESSION REGEX: edit FILE of a fresh copy, expect REGEX on stderr.
expectError() {
    local name="$1" file="$2" edit="$3" regex="$4"
    local c="$tmpDir/$name"
    copyCase "$tutorial" "$c"
    sed -i -E "$edit" "$c/$file"
    cmp -s "$c/$file" "$tutorial/$file" && fail "$name: the edit '$edit' changed nothing"
    local status=0
    (cd "$c" && "$jumpGenerate" > "$tmpDir/$name.out" 2> "$tmpDir/$name.err") || status=$?
    [ "$status" -ne 0 ] || fail "$name: exit status 0"
    grep -Eq "$regex" "$tmpDir/$name.err" || {
        cat "$tmpDir/$name.err"
        fail "$name: stderr does not match '$regex'"
    }
    [ ! -e "$c/0" ] || fail "$name: 0/ written"
    [ ! -e "$c/constant/particleProperties" ] || fail "$name: particleProperties written"
    echo "ok: $name: $(grep -E "$regex" "$tmpDir/$name.err")"
}

line() { grep -n -E "^$2[[:space:]]" "$tutorial/$1" | head -1 | cut -d: -f1; }

expectError negativeDx system/jumpGenerateDict 's/^dx[[:space:]].*/dx -0.001;/' \
    "^system/jumpGenerateDict:$(line system/jumpGenerateDict dx): dx: must be greater than 0"
expectError notANumber system/jumpGenerateDict 's/^length[[:space:]].*/length abc;/' \
    "^system/jumpGenerateDict:$(line system/jumpGenerateDict length): length: expected a number"
expectError typo system/jumpGenerateDict 's/^jumpPosition/jumpPositon/' \
    "^system/jumpGenerateDict:$(line system/jumpGenerateDict jumpPosition): jumpPositon: .*'jumpPosition'"
expectError jumpOutside system/jumpGenerateDict 's/^jumpPosition[[:space:]].*/jumpPosition 2;/' \
    "jumpGenerateDict:[0-9]+: jumpPosition: must lie inside the flume"
expectError tooDeep system/jumpGenerateDict 's/^height[[:space:]].*/height 0.005;/' \
    "jumpGenerateDict:[0-9]+: depth: .*below the channel height"
expectError badType system/jumpGenerateDict 's/^type[[:space:]].*/type flume;/' \
    "jumpGenerateDict:[0-9]+: type: .*channel"
expectError gravityUp constant/physicalProperties 's/^g[[:space:]].*/g (0 9.81);/' \
    "^constant/physicalProperties:[0-9]+: g: "
echo "PASS: broken dictionaries"
