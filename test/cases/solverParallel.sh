#!/usr/bin/env bash
# Case test: wcsphFoam -parallel under mpirun against the serial run, through the real
# decomposePar and reconstructPar (issue 10).
#   solverParallel.sh JUMPGENERATE WCSPHFOAM DECOMPOSEPAR RECONSTRUCTPAR PROJECT_DIR
# The full jump at dx = 4 mm (buffers create, convert and remove particles; the jet and
# the jump cross the cuts), binary fields:
#   - decomposePar then reconstructPar of time 0 gives time 0 back bitwise;
#   - 2 and 3 processes (3 oversubscribed on 2 cores), cuts at equal counts, and 2 with a
#     cut placed by hand right at the end of the inflow buffer's allowed zone: the
#     reconstructed fields at T bitwise equal the serial run's (the sums run over the same
#     neighbours in the same order: cells are ordered by particle id);
#   - a parallel restart (T/2, then T) equal to the uninterrupted parallel run;
#   - refusals: mpirun with the wrong process count, decomposePar over existing processor
#     folders, reconstructPar with a folder missing or from another decomposition, a time
#     incomplete on one processor.
. "$(dirname "${BASH_SOURCE[0]}")/solverCommon.sh"
jumpGenerate="${1:?jumpGenerate binary}"
wcsphFoam="${2:?wcsphFoam binary}"
decomposePar="${3:?decomposePar binary}"
reconstructPar="${4:?reconstructPar binary}"
project="${5:?project folder}"

mpirun="$(command -v mpirun.openmpi || command -v mpirun || true)"
[ -n "$mpirun" ] || fail "no mpirun"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMP_NUM_THREADS=1

T=0.02
half=0.01

# base: the serial run to T, written at T/2 and T.
base="$tmpDir/serial"
makeCase "$project/tutorials/hydraulicJump/fullJump" "$base"
setEntry "$base/system/jumpGenerateDict" dx 0.004
setEntry "$base/system/controlDict" writeFormat binary
setEntry "$base/system/controlDict" endTime "$T"
setEntry "$base/system/controlDict" writeInterval "$half"
setEntry "$base/system/controlDict" writeControl adjustableRunTime
setEntry "$base/system/controlDict" startFrom latestTime
setEntry "$base/system/controlDict" purgeWrite 0
# The tailgate on, with a short time scale so that its velocity moves within T: its mass
# sum is collective, and the parallel runs must still give the serial result bitwise.
python3 - "$base/system/jumpGenerateDict" <<'PY'
import re, sys
p = sys.argv[1]
s = open(p).read()
s, n = re.subn(r'(\noutflow[^{]*\{)', r'\1\n    tailgate { timeScale 0.05; }', s, count=1)
assert n == 1, 'no outflow dictionary in ' + p
open(p, 'w').write(s)
PY
generate "$base"
grep -q "tailgate" "$base/constant/particleProperties" || fail "no tailgate in particleProperties"
fresh="$tmpDir/fresh"
cp -r "$base" "$fresh" # generated, not yet run
solve "$base"
u2="$(awk '/^outflow/ { o = 1 } o && $1 == "velocity" { v = $2; sub(/;.*/, "", v); print v; exit }' "$base/constant/particleProperties")"
uT="$(awk '$1 == "outflowVelocity" { v = $2; sub(/;.*/, "", v); print v; exit }' "$base/$T/uniform/buffers")"
[ -n "$uT" ] && [ "$uT" != "$u2" ] || fail "the tailgate did not act: outflow velocity '$uT' at $T, U2 $u2"
echo "ok: the tailgate moved the outflow velocity from $u2 to $uT m/s"

# par NAME NP [CUTS]: a copy of the generated case run on NP processes.
par() {
    local name="$1" np="$2" cuts="${3:-}" c="$tmpDir/$1"
    rm -rf "$c"
    cp -r "$fresh" "$c"
    setEntry "$c/system/decomposeParDict" numberOfSubdomains "$np"
    [ -z "$cuts" ] || setEntry "$c/system/decomposeParDict" cuts "($cuts)"
    "$decomposePar" -case "$c" > "$c/log.decomposePar" 2>&1 ||
        { cat "$c/log.decomposePar"; fail "$name: decomposePar failed"; }
    "$mpirun" -np "$np" --oversubscribe -x OMP_NUM_THREADS -x OMP_WAIT_POLICY \
        "$wcsphFoam" -case "$c" -parallel > "$c/log.wcsphFoam" 2>&1 ||
        { tail -30 "$c/log.wcsphFoam"; fail "$name: wcsphFoam -parallel failed"; }
    grep -qx 'End' "$c/log.wcsphFoam" || fail "$name: no End in log.wcsphFoam"
    [ "$(grep -c '^Time = ' "$c/log.wcsphFoam")" -gt 0 ] || fail "$name: no time in the log"
    # The log is printed once (by processor 0).
    [ "$(grep -c '^Starting time loop' "$c/log.wcsphFoam")" = 1 ] ||
        fail "$name: the log is printed more than once"
    grep -q '^Parallel$' "$c/log.wcsphFoam" || fail "$name: no parallel summary"
}

# buffersAgree A B TIME: the buffer counters equal, the masses to 1e-12 (summed per
# processor, then over the processors: another order than the serial sum).
buffersAgree() {
    local k
    for k in nextId entered created toOutlet removed backflow; do
        [ "$(foamValue "$1/$3/uniform/buffers" "$k")" = "$(foamValue "$2/$3/uniform/buffers" "$k")" ] ||
            { echo "uniform/buffers $k: $(foamValue "$1/$3/uniform/buffers" "$k") against $(foamValue "$2/$3/uniform/buffers" "$k")"; return 1; }
    done
    [ "$(foamValue "$1/$3/uniform/buffers" outflowVelocity)" = "$(foamValue "$2/$3/uniform/buffers" outflowVelocity)" ] ||
        { echo "uniform/buffers outflowVelocity: $(foamValue "$1/$3/uniform/buffers" outflowVelocity) against $(foamValue "$2/$3/uniform/buffers" outflowVelocity)"; return 1; }
    for k in massIn massOut; do
        awk -v a="$(foamValue "$1/$3/uniform/buffers" "$k")" -v b="$(foamValue "$2/$3/uniform/buffers" "$k")" \
            'BEGIN { d = a - b; if (d < 0) d = -d; m = a < 0 ? -a : a; exit !(d <= 1e-12 * (m + 1e-30)) }' ||
            { echo "uniform/buffers $k differs beyond 1e-12"; return 1; }
    done
}
foamValue() {
    awk -v k="$2" '$1 == k { v = $2; sub(/;.*/, "", v); print v; exit }' "$1"
}

# sameParticles A B TIME: the particle fields bitwise, uniform/time's values.
sameParticles() {
    local f
    for f in "$1/$3"/particles/*; do
        cmp -s "$f" "$2/$3/particles/$(basename "$f")" ||
            { echo "differs: $3/particles/$(basename "$f")"; return 1; }
    done
    for k in value index deltaT deltaT0; do
        [ "$(grep -E "^$k[[:space:]]" "$1/$3/uniform/time")" = \
          "$(grep -E "^$k[[:space:]]" "$2/$3/uniform/time")" ] ||
            { echo "differs: $3/uniform/time $k"; return 1; }
    done
}

# 1. decomposePar -> reconstructPar of time 0: time 0 back, bitwise.
rt="$tmpDir/roundTrip"
cp -r "$fresh" "$rt"
"$decomposePar" -case "$rt" > "$rt/log.decomposePar" 2>&1 || { cat "$rt/log.decomposePar"; fail "decomposePar"; }
[ -d "$rt/processor0/0/particles" ] && [ -d "$rt/processor1/0/particles" ] || fail "no processor folders"
mv "$rt/0" "$rt/0.orig"
"$reconstructPar" -case "$rt" > "$rt/log.reconstructPar" 2>&1 || { cat "$rt/log.reconstructPar"; fail "reconstructPar"; }
for f in "$rt/0.orig"/particles/*; do
    cmp -s "$f" "$rt/0/particles/$(basename "$f")" || fail "round trip: 0/particles/$(basename "$f") differs"
done
n0="$(fieldCount "$rt/0/particles/positions")"
n1="$(fieldCount "$rt/processor0/0/particles/positions")"
n2="$(fieldCount "$rt/processor1/0/particles/positions")"
[ $((n1 + n2)) = "$n0" ] || fail "round trip: $n1 + $n2 particles for $n0"
echo "ok: decomposePar + reconstructPar of time 0 bitwise ($n1 + $n2 = $n0 particles)"

# 2. Parallel runs against the serial one.
# The lowest cut decomposePar allows (the inflow buffer whole on processor 0), from its log.
minCut="$(sed -n 's/.*cuts allowed from x = \([-0-9.e+]*\) m.*/\1/p' "$rt/log.decomposePar")"
[ -n "$minCut" ] || fail "decomposePar does not print the allowed cut range"
atInflow="$(awk -v c="$minCut" 'BEGIN { printf "%.10g", c + 1e-6 }')"
jumpAt="$(awk '$1 == "jumpPosition" { v = $2; sub(/;.*/, "", v); print v; exit }' "$fresh/system/jumpGenerateDict")"
[ -n "$jumpAt" ] || jumpAt=0.7
for run in "np1 1" "np2 2" "np3 3" "cutAtInflow 2 $atInflow" "cutInJump 2 $jumpAt"; do
    set -- $run
    par "$1" "$2" "${3:-}"
    c="$tmpDir/$1"
    "$reconstructPar" -case "$c" > "$c/log.reconstructPar" 2>&1 ||
        { cat "$c/log.reconstructPar"; fail "$1: reconstructPar failed"; }
    for t in "$half" "$T"; do
        sameParticles "$base" "$c" "$t" || fail "$1: time $t differs from the serial run"
        buffersAgree "$base" "$c" "$t" || fail "$1: time $t buffers differ"
    done
    echo "ok: $1: $2 processes${3:+, cut at x = $3 m}: reconstructed $half and $T bitwise" \
         "equal to the serial run ($(fieldCount "$base/$T/particles/positions") particles)"
done

# Another geometry: test/broken/base's short channel (0.2 m, a jet through both buffers).
ch="$tmpDir/channelSerial"
makeCase channel "$ch"
setEntry "$ch/system/controlDict" writeFormat binary
setEntry "$ch/system/controlDict" endTime 0.02
setEntry "$ch/system/controlDict" writeInterval 0.02
setEntry "$ch/system/controlDict" purgeWrite 0
cp "$fresh/system/decomposeParDict" "$ch/system/"
generate "$ch"
chp="$tmpDir/channelParallel"
cp -r "$ch" "$chp"
solve "$ch"
"$decomposePar" -case "$chp" > "$chp/log.decomposePar" 2>&1 || { cat "$chp/log.decomposePar"; fail "channel: decomposePar"; }
"$mpirun" -np 2 --oversubscribe -x OMP_NUM_THREADS "$wcsphFoam" -case "$chp" -parallel \
    > "$chp/log.wcsphFoam" 2>&1 || { tail -20 "$chp/log.wcsphFoam"; fail "channel: wcsphFoam"; }
"$reconstructPar" -case "$chp" > "$chp/log.reconstructPar" 2>&1 || { cat "$chp/log.reconstructPar"; fail "channel: reconstructPar"; }
sameParticles "$ch" "$chp" 0.02 || fail "channel: 2 processes differ from the serial run"
echo "ok: the short channel on 2 processes bitwise the serial run"

# Particle shifting of the whole water (sun2017 with the density correction: three more
# pair passes, which read the neighbours' shifts; wallBand 0, where the tutorial and so the
# runs above shift the bed row only) on 3 processes against the serial run.
shs="$tmpDir/shiftSerial"
cp -r "$fresh" "$shs"
sed -i -E '/^shifting/,/^}/ { s/^([[:space:]]*type[[:space:]]+)none;/\1sun2017;/; s/^([[:space:]]*wallBand[[:space:]]+)[^;]*;/\10;/ }' \
    "$shs/system/sphSchemes"
grep -Eq '^[[:space:]]*type[[:space:]]+sun2017;' "$shs/system/sphSchemes" || fail "shifting: not switched on"
if grep -E '^[[:space:]]*wallBand[[:space:]]' "$shs/system/sphSchemes" | grep -Evq 'wallBand[[:space:]]+0;'; then fail "shifting: wallBand not 0"; fi
shp="$tmpDir/shiftParallel"
cp -r "$shs" "$shp"
solve "$shs"
setEntry "$shp/system/decomposeParDict" numberOfSubdomains 3
"$decomposePar" -case "$shp" > "$shp/log.decomposePar" 2>&1 || fail "shifting: decomposePar"
"$mpirun" -np 3 --oversubscribe -x OMP_NUM_THREADS "$wcsphFoam" -case "$shp" -parallel \
    > "$shp/log.wcsphFoam" 2>&1 || { tail -20 "$shp/log.wcsphFoam"; fail "shifting: wcsphFoam"; }
"$reconstructPar" -case "$shp" > "$shp/log.reconstructPar" 2>&1 || fail "shifting: reconstructPar"
sameParticles "$shs" "$shp" "$T" || fail "shifting: 3 processes differ from the serial run"
echo "ok: particle shifting (sun2017) on 3 processes bitwise the serial run"

# Re-balancing: a cut placed far from equal counts (processor 0 holds the inflow reach
# only), checked every 5 steps: the cuts move (hundreds of particles migrate at once, some
# across more than one slab on 3 processes) and the result is still the serial one.
for run in "rebalance2 2 0.2" "rebalance3 3 0.2 0.5"; do
    set -- $run
    name="$1" np="$2"
    shift 2
    c="$tmpDir/$name"
    rm -rf "$c"
    cp -r "$fresh" "$c"
    setEntry "$c/system/decomposeParDict" numberOfSubdomains "$np"
    setEntry "$c/system/decomposeParDict" cuts "($*)"
    setEntry "$c/system/decomposeParDict" rebalanceInterval 5
    setEntry "$c/system/decomposeParDict" maxImbalance 0.05
    "$decomposePar" -case "$c" > "$c/log.decomposePar" 2>&1 || { cat "$c/log.decomposePar"; fail "$name: decomposePar"; }
    "$mpirun" -np "$np" --oversubscribe -x OMP_NUM_THREADS "$wcsphFoam" -case "$c" -parallel \
        > "$c/log.wcsphFoam" 2>&1 || { tail -20 "$c/log.wcsphFoam"; fail "$name: wcsphFoam"; }
    moved="$(sed -n 's/^ *\([0-9]*\) re-balancings.*/\1/p' "$c/log.wcsphFoam")"
    [ -n "$moved" ] && [ "$moved" -ge 1 ] || { grep -A4 '^Parallel' "$c/log.wcsphFoam"; fail "$name: no re-balancing"; }
    "$reconstructPar" -case "$c" > "$c/log.reconstructPar" 2>&1 || { cat "$c/log.reconstructPar"; fail "$name: reconstructPar"; }
    for t in "$half" "$T"; do
        sameParticles "$base" "$c" "$t" || fail "$name: time $t differs from the serial run"
    done
    echo "ok: $name: cuts ($*) re-balanced $moved times ($(grep -o 'cuts now at x = .*' "$c/log.wcsphFoam")):" \
         "still bitwise the serial run"
done

# 3. A parallel restart: 0 -> T/2, then T/2 -> T, equal to the uninterrupted run.
rs="$tmpDir/restart"
cp -r "$fresh" "$rs"
setEntry "$rs/system/controlDict" endTime "$half"
"$decomposePar" -case "$rs" > "$rs/log.decomposePar" 2>&1 || fail "restart: decomposePar"
"$mpirun" -np 2 --oversubscribe -x OMP_NUM_THREADS "$wcsphFoam" -case "$rs" -parallel \
    > "$rs/log.wcsphFoam.1" 2>&1 || { tail -20 "$rs/log.wcsphFoam.1"; fail "restart: first leg"; }
setEntry "$rs/system/controlDict" endTime "$T"
"$mpirun" -np 2 --oversubscribe -x OMP_NUM_THREADS "$wcsphFoam" -case "$rs" -parallel \
    > "$rs/log.wcsphFoam.2" 2>&1 || { tail -20 "$rs/log.wcsphFoam.2"; fail "restart: second leg"; }
grep -q "Reading particles from $half/particles" "$rs/log.wcsphFoam.2" ||
    fail "restart: the second leg did not start from $half"
"$reconstructPar" -case "$rs" -latestTime > "$rs/log.reconstructPar" 2>&1 ||
    { cat "$rs/log.reconstructPar"; fail "restart: reconstructPar"; }
sameParticles "$base" "$rs" "$T" || fail "restart: time $T differs from the uninterrupted run"
echo "ok: parallel restart at $half equals the uninterrupted run at $T bitwise"

# 4. Refusals, each with its message and a non-zero status.
# expectFail NAME PATTERN COMMAND...: must fail and print PATTERN.
expectFail() {
    local name="$1" pattern="$2" out status
    shift 2
    set +e
    out="$("$@" 2>&1)"
    status=$?
    set -e
    [ "$status" -ne 0 ] || fail "$name: status 0"
    echo "$out" | grep -q -- "$pattern" || { echo "$out" | tail -8; fail "$name: no '$pattern'"; }
    echo "ok: $name refused: $(echo "$out" | grep -m1 -- "$pattern" | sed 's/^ *//')"
}
c="$tmpDir/np2"
expectFail "decomposePar over processor folders" "already decomposed" \
    "$decomposePar" -case "$c"
expectFail "mpirun -np 3 on 2 subdomains" "subdomains" \
    "$mpirun" -np 3 --oversubscribe -x OMP_NUM_THREADS "$wcsphFoam" -case "$c" -parallel
bad="$tmpDir/badCuts"
cp -r "$fresh" "$bad"
setEntry "$bad/system/decomposeParDict" cuts "(-0.01)"
expectFail "a cut inside the inflow buffer" "decomposeParDict.*cuts.*inflow buffer" \
    "$decomposePar" -case "$bad"
setEntry "$bad/system/decomposeParDict" numberOfSubdomains 3
setEntry "$bad/system/decomposeParDict" cuts "(0.6 0.61)"
expectFail "a slab narrower than the halo" "less than the halo width" \
    "$decomposePar" -case "$bad"
mv "$c/processor1" "$c/p1.away"
expectFail "reconstructPar with processor1 missing" "processor folders" \
    "$reconstructPar" -case "$c"
mv "$c/p1.away" "$c/processor1"
cp "$c/processor1/decomposition" "$c/p1.decomposition"
sed -i -E 's/^(cuts[[:space:]]+\()([0-9.e+-]+)/\10.5/' "$c/processor1/decomposition"
expectFail "reconstructPar with a folder of another decomposition" "another decomposition" \
    "$reconstructPar" -case "$c"
mv "$c/p1.decomposition" "$c/processor1/decomposition"
rm -rf "$c/$T" "$c/processor1/$T/uniform/time"
"$reconstructPar" -case "$c" -latestTime > "$c/log.reconstructPar.2" 2>&1 ||
    { cat "$c/log.reconstructPar.2"; fail "reconstructPar -latestTime with an incomplete time"; }
grep -q "Time $T: not complete on processor1" "$c/log.reconstructPar.2" ||
    fail "the incomplete time $T is not named"
[ ! -d "$c/$T" ] || fail "an incomplete time was reconstructed"
echo "ok: a time incomplete on one processor is named and not reconstructed"
# 5. A process killed (SIGKILL) in the middle of a run that writes often: mpirun ends the
# others; no time folder is left that reconstructPar takes for complete but is not, and
# every time it merges is whole.
k="$tmpDir/kill"
cp -r "$fresh" "$k"
setEntry "$k/system/controlDict" endTime 1
setEntry "$k/system/controlDict" writeInterval 0.002
"$decomposePar" -case "$k" > "$k/log.decomposePar" 2>&1 || fail "kill: decomposePar"
"$mpirun" -np 2 --oversubscribe -x OMP_NUM_THREADS "$wcsphFoam" -case "$k" -parallel \
    > "$k/log.wcsphFoam" 2>&1 &
mpiPid=$!
for _ in $(seq 1 100); do
    [ "$(timeFolders "$k/processor1" | wc -l)" -ge 4 ] && break
    sleep 0.1
done
victim="$(pgrep -f -- "wcsphFoam -case $k -parallel" | tail -1 || true)"
[ -n "$victim" ] || fail "kill: no wcsphFoam process to kill"
kill -KILL "$victim"
set +e
wait "$mpiPid"
status=$?
set -e
[ "$status" -ne 0 ] || fail "kill: mpirun exited 0 after a process was killed"
# mpirun can return while the surviving rank is still exiting (slow under the sanitizers on
# a loaded machine), and that rank holds the case lock until it has gone: wait for it.
for _ in $(seq 1 300); do
    pgrep -f -- "wcsphFoam -case $k -parallel" > /dev/null || break
    sleep 0.1
done
! pgrep -f -- "wcsphFoam -case $k -parallel" > /dev/null ||
    fail "kill: a wcsphFoam process of the killed run still runs 30 s after mpirun ended"
"$reconstructPar" -case "$k" -noZero > "$k/log.reconstructPar" 2>&1 ||
    { cat "$k/log.reconstructPar"; fail "kill: reconstructPar"; }
merged=0
for t in $(timeFolders "$k"); do
    [ "$t" = 0 ] && continue
    checkTimeFolder "$k" "$t"
    merged=$((merged + 1))
done
[ "$merged" -ge 1 ] || fail "kill: no time reconstructed"
echo "ok: a process killed at $(timeFolders "$k/processor0" | tail -1) s: $merged whole times reconstructed," \
     "$(grep -c 'not complete' "$k/log.reconstructPar" || true) incomplete ones named and skipped"
# The killed run restarts (startFrom latestTime) from the latest time that every
# processor holds.
common="$( (timeFolders "$k/processor0"; timeFolders "$k/processor1") | sort -g | uniq -d | tail -1)"
newest0="$(latestTime "$k/processor0")"
newest1="$(latestTime "$k/processor1")"
setEntry "$k/system/controlDict" endTime "$(awk -v t="$common" 'BEGIN { printf "%.10g", t + 0.004 }')"
"$mpirun" -np 2 --oversubscribe -x OMP_NUM_THREADS "$wcsphFoam" -case "$k" -parallel \
    > "$k/log.wcsphFoam.restart" 2>&1 || { tail -20 "$k/log.wcsphFoam.restart"; fail "kill: the restart failed"; }
grep -q "Reading particles from $common/particles" "$k/log.wcsphFoam.restart" ||
    { grep -m3 "Reading\|not on every" "$k/log.wcsphFoam.restart"; fail "kill: the restart did not start from $common"; }
echo "ok: the killed run restarts from $common, the latest time both processors hold" \
     "(processor0 $newest0, processor1 $newest1 before the restart)"

# 6. SIGTERM to the solver processes (what runParallel forwards): every processor writes
# the same current time, and mpirun exits 0.
sg="$tmpDir/signal"
cp -r "$fresh" "$sg"
setEntry "$sg/system/controlDict" endTime 5
setEntry "$sg/system/controlDict" writeInterval 5
"$decomposePar" -case "$sg" > "$sg/log.decomposePar" 2>&1 || fail "signal: decomposePar"
"$mpirun" -np 2 --oversubscribe -x OMP_NUM_THREADS "$wcsphFoam" -case "$sg" -parallel \
    > "$sg/log.wcsphFoam" 2>&1 &
mpiPid=$!
for _ in $(seq 1 200); do
    grep -q '^Starting time loop' "$sg/log.wcsphFoam" 2> /dev/null && break
    sleep 0.1
done
sleep 1
pkill -TERM -P "$mpiPid" || fail "signal: no process to signal"
set +e
wait "$mpiPid"
status=$?
set -e
[ "$status" -eq 0 ] || { tail -20 "$sg/log.wcsphFoam"; fail "signal: mpirun exited $status"; }
t0="$(latestTime "$sg/processor0")" t1="$(latestTime "$sg/processor1")"
[ "$t0" = "$t1" ] && [ "$t0" != 0 ] || fail "signal: processors hold $t0 and $t1"
checkTimeFolder "$sg/processor0" "$t0"
checkTimeFolder "$sg/processor1" "$t1"
grep -qx 'End' "$sg/log.wcsphFoam" || fail "signal: no End"
echo "ok: SIGTERM to the processes: both wrote $t0, mpirun exited 0"

echo "PASS: parallel runs"
