#!/usr/bin/env bash
# Case test: nothing half-written. wcsphFoam is killed with SIGKILL at random moments of a
# small run that writes a time folder every step in ascii with 17 digits (writing is then a
# good part of the run, so that kills land inside writes too); after each kill every numeric time folder must be complete (all field files,
# equal counts, closed lists, uniform/time naming it), and 'startFrom latestTime' must then
# continue: the last run reaches endTime, and the case holds no temporary folder.
#   solverKill.sh JUMPGENERATE WCSPHFOAM [KILLS] [SEED]
. "$(dirname "${BASH_SOURCE[0]}")/solverCommon.sh"
jumpGenerate="${1:?jumpGenerate binary}"
wcsphFoam="${2:?wcsphFoam binary}"
kills="${3:-8}"
seed="${4:-$$}"
RANDOM="$seed"
echo "seed $seed (rerun with: $0 $1 $2 $kills $seed)"

c="$tmpDir/case"
makeCase channel "$c"
setEntry "$c/system/jumpGenerateDict" dx 0.002
setEntry "$c/system/controlDict" startFrom latestTime
setEntry "$c/system/controlDict" endTime 0.004
setEntry "$c/system/controlDict" writeControl timeStep
setEntry "$c/system/controlDict" writeInterval 1
setEntry "$c/system/controlDict" writeFormat ascii
setEntry "$c/system/controlDict" writePrecision 17
generate "$c"

checkAll() {
    local t
    for t in $(timeFolders "$c"); do
        checkTimeFolder "$c" "$t"
    done
}

# How long a whole run takes here and now: the kills are spread over that time, so the
# test neither depends on the speed of the machine nor lets the run finish unkilled.
cp -r "$c" "$tmpDir/reference"
t0="$(date +%s%N)"
solve "$tmpDir/reference" -threads 1
runMs=$(( ($(date +%s%N) - t0) / 1000000 ))
echo "an uninterrupted run takes ${runMs} ms ($(timeFolders "$tmpDir/reference" | wc -l) time folders)"

landed=0
for k in $(seq 1 "$kills"); do
    latest="$(latestTime "$c")"
    # Each leg restarts from the latest folder and is killed after a random fraction of the
    # time of a whole run (3..30 %): anywhere in a step or inside a write.
    delayMs=$(( runMs * (3 + RANDOM % 28) / 100 ))
    delay="$(printf '%d.%03d' $((delayMs / 1000)) $((delayMs % 1000)))"
    "$wcsphFoam" -case "$c" -threads 1 > "$tmpDir/log.$k" 2>&1 &
    pid=$!
    sleep "$delay"
    if kill -KILL "$pid" 2> /dev/null; then
        landed=$((landed + 1))
    fi
    wait "$pid" 2> /dev/null || true
    checkAll
    echo "kill $k after ${delay}s: started from $latest, latest now $(latestTime "$c")," \
         "$(timeFolders "$c" | wc -l) complete time folders," \
         "$(find "$c" -maxdepth 1 -name '.*tmp-*' | wc -l) temporaries left (killed in a write)"
    [ "$(latestTime "$c")" != 0.004 ] || break
done
[ "$landed" -ge 2 ] || fail "only $landed kills landed (the run is too short for the delays)"

# The last leg must continue to endTime and clean the temporaries of the killed runs.
if [ "$(latestTime "$c")" != 0.004 ]; then
    from="$(latestTime "$c")"
    solve "$c"
    grep -q "Reading particles from $from/particles" "$c/log.wcsphFoam" ||
        fail "the final run did not start from the latest time $from"
fi
[ "$(latestTime "$c")" = 0.004 ] || fail "the final run ended at $(latestTime "$c"), not 0.004"
checkAll
leftovers="$(find "$c" -maxdepth 1 -name '.*' ! -name . | wc -l)"
[ "$leftovers" -eq 0 ] || { ls -a "$c"; fail "temporary folders left after the final run"; }
echo "PASS: $landed SIGKILLs, every time folder complete, the restarts reached endTime"
