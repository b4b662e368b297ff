#!/usr/bin/env bash
# Case test: SIGTERM and SIGINT make wcsphFoam write the current time as a complete time
# folder, say so, and exit 0 (like stopAt writeNow); a restart continues from that folder.
# The solver never touches the user's files: system/, constant/ and 0/ are unchanged by
# the runs (md5 sums before and after).
#   solverSignals.sh JUMPGENERATE WCSPHFOAM
. "$(dirname "${BASH_SOURCE[0]}")/solverCommon.sh"
jumpGenerate="${1:?jumpGenerate binary}"
wcsphFoam="${2:?wcsphFoam binary}"

c="$tmpDir/case"
makeCase channel "$c"
setEntry "$c/system/controlDict" startFrom latestTime
# Long enough that the signal always arrives before the end; no write on the way.
setEntry "$c/system/controlDict" endTime 100
setEntry "$c/system/controlDict" writeInterval 50
generate "$c"
userFiles() {
    (cd "$c" && find system constant 0 -type f -print0 | sort -z | xargs -0 md5sum)
}
userFiles > "$tmpDir/user.before"

# stopWith SIGNAL: start, wait until the time loop runs, send SIGNAL, check the result.
stopWith() {
    local sig="$1" log="$tmpDir/log.$1" before
    before="$(latestTime "$c")"
    "$wcsphFoam" -case "$c" > "$log" 2>&1 &
    local pid=$! waited=0
    until grep -q '^Starting time loop' "$log"; do
        sleep 0.1
        waited=$((waited + 1))
        [ "$waited" -lt 300 ] || { kill -KILL "$pid"; fail "$sig: the run did not start"; }
        kill -0 "$pid" 2> /dev/null || { cat "$log"; fail "$sig: the run ended early"; }
    done
    sleep 0.5
    kill "-$sig" "$pid"
    local status=0
    wait "$pid" || status=$?
    [ "$status" -eq 0 ] || { tail "$log"; fail "$sig: exit status $status (expected 0)"; }
    grep -q "caught signal" "$log" || { tail "$log"; fail "$sig: no 'caught signal' message"; }
    grep -qx 'End' "$log" || fail "$sig: no End in the log"
    local t
    t="$(latestTime "$c")"
    [ "$t" != "$before" ] || fail "$sig: no new time folder written"
    checkTimeFolder "$c" "$t"
    grep -q "^Time = $t\$" "$log" || fail "$sig: the log does not report the write of $t"
    echo "ok: $sig: $(grep 'caught signal' "$log" | sed 's/^[-> ]*//'); wrote $t"
}

stopWith TERM
stopWith INT
# A restart continues from the folder the signal wrote.
from="$(latestTime "$c")"
setEntry "$c/system/controlDict" endTime "$(awk -v t="$from" 'BEGIN { printf "%.10g", t + 0.005 }')"
solve "$c"
grep -q "Reading particles from $from/particles" "$c/log.wcsphFoam" ||
    fail "the restart did not start from $from"
checkTimeFolder "$c" "$(latestTime "$c")"
echo "ok: restart from $from reached $(latestTime "$c")"

# Only controlDict was edited by this test: the solver changed no user file.
userFiles > "$tmpDir/user.after"
diff <(grep -v controlDict "$tmpDir/user.before") <(grep -v controlDict "$tmpDir/user.after") ||
    fail "wcsphFoam changed files in system/, constant/ or 0/"
echo "PASS: SIGTERM and SIGINT write the current time and exit 0; user files untouched"
