#!/usr/bin/env bash
# Case test: a diverging run is diagnosed. The tiny tank with a sound speed far too small
# (c0 = 0.2 m/s written into constant/particleProperties, about 30 times too small) must
# stop with exit status 1 and one message naming the time, the particle id, its position
# and the quantity; write the failing state into failed.<time>/ (complete, ascii, with a
# 'reason' file); keep the last good time folder (complete, earlier than the failure); and
# the case must still restart from that folder. Two triggers: the density band (default
# 0.2) and, with the band opened to 5, a fluid particle crossing the bed (found by the
# periodic check, and with it off by the check before each write).
#   solverDivergence.sh JUMPGENERATE WCSPHFOAM
. "$(dirname "${BASH_SOURCE[0]}")/solverCommon.sh"
jumpGenerate="${1:?jumpGenerate binary}"
wcsphFoam="${2:?wcsphFoam binary}"

# diverge NAME QUANTITY EDIT RESTART: QUANTITY is the text the message must hold.
diverge() {
    local name="$1" quantity="$2" edit="$3" restart="$4" c="$tmpDir/$1"
    makeCase tank "$c"
    setEntry "$c/system/controlDict" endTime 1
    setEntry "$c/system/controlDict" writeInterval 0.01
    generate "$c"
    setEntry "$c/constant/particleProperties" c0 0.2
    eval "$edit"
    local status=0
    "$wcsphFoam" -case "$c" > "$c/log.wcsphFoam" 2> "$c/err" || status=$?
    [ "$status" -eq 1 ] || { tail "$c/log.wcsphFoam" "$c/err"; fail "$name: exit status $status"; }
    [ "$(grep -c FATAL "$c/err")" -eq 1 ] || { cat "$c/err"; fail "$name: not one message"; }
    local msg
    msg="$(grep -A1 FATAL "$c/err" | tail -1)"
    for want in "run diverged at t = " "$quantity" "particle id " " at (" "rho = "; do
        grep -qF -- "$want" <<< "$msg" || { cat "$c/err"; fail "$name: message lacks '$want'"; }
    done
    grep -q 'the last good time folder is kept' "$c/err" || fail "$name: no word on the last time"

    local failed
    failed="$(cd "$c" && ls -d failed.* 2> /dev/null)"
    [ "$(echo "$failed" | wc -w)" -eq 1 ] || fail "$name: expected one failed.<time> folder"
    grep -qF "failing state is in $c/$failed" "$c/err" || fail "$name: message does not name $failed"
    local tFail="${failed#failed.}"
    checkTimeFolder "$c" "$failed" "$tFail"
    [ -s "$c/$failed/reason" ] || fail "$name: no $failed/reason"
    grep -qF "$quantity" "$c/$failed/reason" || fail "$name: $failed/reason lacks the quantity"
    grep -Eq '^ *format +ascii;' "$c/$failed/particles/positions" || fail "$name: failed state not ascii"

    local last
    last="$(latestTime "$c")"
    checkTimeFolder "$c" "$last"
    awk -v a="$last" -v b="$tFail" 'BEGIN { exit !(a + 0 < b + 0) }' ||
        fail "$name: last good time $last is not before the failure at $tFail"
    [ "$last" != 0 ] || fail "$name: diverged before the first write (make the case slower)"
    grep -q "^Time = $last\$" "$c/log.wcsphFoam" || fail "$name: $last was not written by the run"

    echo "ok: $name: $(sed 's/^ *//' <<< "$msg")"
    echo "    $failed/ written, $last kept"
    [ "$restart" = restart ] || return 0
    # The last good time is a valid restart point: with a sane c0 it runs on.
    setEntry "$c/constant/particleProperties" c0 7.0035705
    setEntry "$c/system/sphSchemes" densityBand 0.2   # the default: the last good time is within it
    setEntry "$c/system/controlDict" endTime "$(awk -v t="$last" 'BEGIN { print t + 0.002 }')"
    solve "$c"
    grep -q "Reading particles from $last/particles" "$c/log.wcsphFoam" ||
        fail "$name: the restart did not start from $last"
    echo "    restart from $last with c0 put right reached $(latestTime "$c")"
}

diverge densityBand "density outside the band" ':' restart
diverge wallCrossing "fluid particle crossed a wall" \
    'setEntry "$c/system/sphSchemes" densityBand 5' norestart
# With the periodic check off, the check before each write still stops the run: no time
# folder may hold a fluid particle behind a wall.
diverge wallCrossingAtWrite "fluid particle crossed a wall" \
    'setEntry "$c/system/sphSchemes" densityBand 5; setEntry "$c/system/sphSchemes" wallCheckInterval 0' norestart
echo "PASS: divergence diagnosed, failing state written, last good time kept"
