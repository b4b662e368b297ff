#!/usr/bin/env bash
# Case test (issue 4): uniform supercritical flow (h = 0.02 m, U = 0.5 m/s) through a 0.4 m
# channel with the same state at the inflow and the outflow buffers: no jump may form, the
# depth must stay within 2 % of h upstream and downstream, the discharge through the
# channel and out of the outflow buffer within 2 % of h U, and no particle may be lost.
#   uniformChannel.sh CASE_DIR JUMPGENERATE WCSPHFOAM JUMPSAMPLE
set -u
src="${1:?case folder}"
tmpDir=$(mktemp -d)
trap 'rm -rf "$tmpDir"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
c="$tmpDir/case"
cp -r "$src" "$c"
export OMP_NUM_THREADS="${OMP_NUM_THREADS:-1}"
"$2" -case "$c" > "$c/log.jumpGenerate" 2>&1 || { cat "$c/log.jumpGenerate"; fail jumpGenerate; }
"$3" -case "$c" > "$c/log.wcsphFoam" 2>&1 || { tail -20 "$c/log.wcsphFoam"; fail wcsphFoam; }
"$4" -case "$c" -noPlots > "$c/log.jumpSample" 2>&1 || { tail -20 "$c/log.jumpSample"; fail jumpSample; }
report="$c/postProcessing/jumpSample/report.dat"
# The value is the first field after the key (keys are left-aligned from column 3).
get() { awk -v k="  $1 " 'substr($0, 1, length(k)) == k { s = substr($0, length(k) + 1); split(s, a, " "); print a[1]; exit }' "$report"; }
within() { # name value reference tolerance
    awk -v v="$2" -v r="$3" -v t="$4" 'BEGIN { e = (v - r) / r; if (e < 0) e = -e; exit !(e <= t) }' ||
        fail "$1 = $2, not within $(awk -v t="$4" 'BEGIN{print 100*t}') % of $3"
    echo "ok: $1 = $2 (reference $3)"
}
within "upstream depth" "$(get 'h1 measured')" 0.02 0.02
within "downstream depth" "$(get 'h2 measured')" 0.02 0.02
within "discharge in the channel" "$(get 'q upstream range')" 0.01 0.02
within "discharge out of the outflow buffer" "$(get 'q out (buffer counters)')" 0.01 0.02
within "discharge into the channel" "$(get 'q in (buffer counters)')" 0.01 0.02
[ "$(get 'back through the inlet')" = "0" ] || fail "particles went back through the inlet"
[ "$(get 'behind a wall (max)')" = "0" ] || fail "particles behind a wall"
[ "$(get 'unaccounted')" = "0" ] || fail "buffer bookkeeping: particles unaccounted for"
echo "PASS: uniform channel"
