# Helpers shared by the generate*.sh case tests (sourced, not run).
set -euo pipefail

fail() {
    echo "FAIL: $*" >&2
    exit 1
}

# A fresh temporary folder, removed when the test ends.
tmpDir="$(mktemp -d "${TMPDIR:-/tmp}/wcsph-generate.XXXXXX")"
trap 'rm -rf "$tmpDir"' EXIT

# copyCase SRC DEST: the dictionaries of a tutorial, without outputs left in the source.
copyCase() {
    mkdir -p "$2"
    cp -r "$1/system" "$1/constant" "$2/"
    for f in Allrun Allclean; do
        [ -f "$1/$f" ] && cp "$1/$f" "$2/"
    done
    rm -f "$2/constant/particleProperties" "$2"/system/*.orig "$2"/constant/*.orig
}

# checkGenerated CASE LOG: what a successful jumpGenerate leaves behind.
checkGenerated() {
    local case="$1" log="$2" f
    grep -qx 'End' "$log" || fail "no 'End' in $log"
    for f in positions U rho p mass kind id mirror; do
        [ -s "$case/0/particles/$f" ] || fail "missing or empty 0/particles/$f"
    done
    [ -s "$case/0/uniform/time" ] || fail "missing 0/uniform/time"
    local props="$case/constant/particleProperties"
    [ -s "$props" ] || fail "missing constant/particleProperties"
    grep -q '^FoamFile' "$props" || fail "particleProperties has no FoamFile header"
    for f in type dx rho0 c0 g nWallLayers domain particles; do
        grep -Eq "^$f([[:space:]]|$)" "$props" || fail "particleProperties lacks '$f'"
    done
    # The particle count of the field files is the one particleProperties announces.
    local n total
    n="$(grep -a -m1 -E '^[0-9]+$' "$case/0/particles/positions")"
    total="$(sed -n -E 's/^[[:space:]]*total[[:space:]]+([0-9]+);/\1/p' "$props")"
    [ -n "$n" ] && [ "$n" = "$total" ] ||
        fail "positions holds '$n' particles, particleProperties says '$total'"
    [ "$n" -gt 0 ] || fail "no particles"
    ls -a "$case" | grep -q '\.tmp-' && fail "temporary folder left in $case"
    return 0
}
