#!/usr/bin/env bash
#------------------------------------------------------------------------------
# Broken-input corpus: every case must fail cleanly with its expected message (or, for a
# valid input, run correctly), under a timeout and a memory cap.
#
#   test/broken/run.sh [-jumpGenerate EXE] [-wcsphFoam EXE] [-jumpSample EXE]
#                      [-particlesToVTK EXE] [-timeout S] [-memory KB] [-show] [-keep]
#                      [CASE ...]
#
# CASE is a folder name under test/broken/cases/ (default: all of them). The applications
# are taken from the options, else from PATH, else from <project>/bin. Defaults: -timeout 60
# (seconds, per application run, also for building the base), -memory 4000000 (KB, ulimit
# -v; 0 = no cap; no cap either for sanitizer builds, which reserve terabytes of address
# space), so that a regression (a hang, a read without end) cannot hang ctest.
#
# A case folder holds
#   app       the command line to run, e.g. "wcsphFoam" or "jumpSample -time 0"
#   base      "tank" or "channel" (a base case of test/broken/base/), then optional words:
#             dicts (do not run jumpGenerate), ascii (writeFormat ascii before jumpGenerate),
#             run (also run wcsphFoam to endTime before breaking the case)
#   expected  the substring(s) that must appear on stderr, one per line (file:line: keyword:
#             message where a file and line exist); for a status-0 case a description
#   system/ constant/ 0/ ...   optional files copied over the base case
#   patch     optional bash script run inside the case (test/broken/helpers.sh is sourced)
#   status    optional "0": the input is valid, the run must succeed (exit 0); default 1
#   check     optional bash run in the case after a status-0 run; must succeed
#   during    optional bash started in the background in the case right after the
#             application (edits during the run, a second solver); $WCSPHFOAM, $JUMPGENERATE,
#             $JUMPSAMPLE, $PARTICLESTOVTK name the binaries
#   readonly  optional, present: the case folder is made read-only (chmod -R a-w) before the
#             run; run as root, the application then runs as user 'nobody' (setpriv; the case
#             is skipped, as passed with a note, when setpriv is missing)
# Patches may use $OUTSIDE: a folder next to the case (outside it) holding the file 'secret'
# (line: HOSTILE-SECRET-LINE); the environment has HOSTILE_SECRET=HOSTILE-ENV-VALUE. Neither
# text may appear in the output of any application.
#
# A status-1 case passes when the application exits 1 within the timeout, prints every
# expected line on stderr, at most one FATAL, no internal/sanitizer/crash text, nothing from
# outside the case, and leaves the case as it was (listing with sizes and md5 sums).
# A status-0 case passes when it exits 0, prints no internal/crash text and nothing from
# outside, writes no 'nan'/'inf' into a text file, and its 'check' (if any) succeeds.
# -show prints each case's stderr (to write a new 'expected'); -keep keeps the temp folder.
#------------------------------------------------------------------------------
set -uo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
project="$(cd "$here/../.." && pwd)"
broken="$here"
export OMP_WAIT_POLICY="${OMP_WAIT_POLICY:-passive}"
export HOSTILE_SECRET=HOSTILE-ENV-VALUE

declare -A exe=()
show=0
keep=0
limitS=60
limitKB=4000000
cases=()
while [ "$#" -gt 0 ]; do
    case "$1" in
        -jumpGenerate | -wcsphFoam | -jumpSample | -particlesToVTK)
            exe[${1#-}]="${2:?$1 needs a path}"
            shift
            ;;
        -timeout) limitS="${2:?}"; shift ;;
        -memory) limitKB="${2:?}"; shift ;;
        -show) show=1 ;;
        -keep) keep=1 ;;
        -h | -help | --help) sed -n '3,43p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
        -*) echo "run.sh: unknown option '$1'" >&2; exit 2 ;;
        *) cases+=("$1") ;;
    esac
    shift
done
for app in jumpGenerate wcsphFoam jumpSample particlesToVTK; do
    if [ -z "${exe[$app]:-}" ]; then
        exe[$app]="$(command -v "$app" 2> /dev/null || echo "$project/bin/$app")"
    fi
    case "${exe[$app]}" in
        /*) ;;
        *) exe[$app]="$PWD/${exe[$app]}" ;;
    esac
done
# Sanitizer builds reserve terabytes of address space: no ulimit -v for them.
if [ "$limitKB" != 0 ] && grep -qa '__asan_init' "${exe[wcsphFoam]}" 2> /dev/null; then
    limitKB=0
fi
export JUMPGENERATE="${exe[jumpGenerate]}" WCSPHFOAM="${exe[wcsphFoam]}" \
    JUMPSAMPLE="${exe[jumpSample]}" PARTICLESTOVTK="${exe[particlesToVTK]}"
if [ "${#cases[@]}" -eq 0 ]; then
    for d in "$here"/cases/*/; do
        cases+=("$(basename "$d")")
    done
fi

tmpRoot="$(mktemp -d "${TMPDIR:-/tmp}/wcsph-broken.XXXXXX")"
chmod 755 "$tmpRoot"
if [ "$keep" = 0 ]; then
    trap 'chmod -R u+w "$tmpRoot" 2> /dev/null; rm -rf "$tmpRoot"' EXIT
else
    echo "temporary folder: $tmpRoot"
fi

listing() {
    (cd "$1" && find . -printf '%y %s %p\n' | sort -k3 && find . -type f -print0 | sort -z |
        xargs -0 -r md5sum 2> /dev/null)
}

# limited OUTFILE CMD...: CMD under the timeout and memory cap; peak RSS (KB) into OUTFILE.
limited() {
    local mem="$1"
    shift
    (if [ "$limitKB" != 0 ]; then ulimit -v "$limitKB" 2> /dev/null; fi
        if [ -x /usr/bin/time ]; then
            exec /usr/bin/time -q -f '%M' -o "$mem" timeout -k 5 "$limitS" "$@"
        fi
        exec timeout -k 5 "$limitS" "$@")
}

makeBase() {
    local name="$1" dest="${!#}" opts=" ${*:2:$#-2} "
    [ -d "$broken/base/$name" ] || { echo "unknown base '$name'"; return 1; }
    mkdir -p "$dest"
    cp -r "$broken/base/$name/system" "$broken/base/$name/constant" "$dest/"
    if [[ "$opts" == *" ascii "* ]]; then
        sed -i -E 's/^writeFormat[[:space:]].*/writeFormat     ascii;/' "$dest/system/controlDict"
    fi
    if [[ "$opts" != *" dicts "* ]]; then
        (cd "$dest" && limited /dev/null "${exe[jumpGenerate]}" > log.jumpGenerate 2>&1) ||
            { echo "base '$name': jumpGenerate failed"; cat "$dest/log.jumpGenerate"; return 1; }
        rm -f "$dest/log.jumpGenerate"
    fi
    if [[ "$opts" == *" run "* ]]; then
        (cd "$dest" && limited /dev/null "${exe[wcsphFoam]}" > log.wcsphFoam 2>&1) ||
            { echo "base '$name': wcsphFoam failed"; tail "$dest/log.wcsphFoam"; return 1; }
        rm -f "$dest/log.wcsphFoam"
    fi
}

runCase() {
    local name="$1" src="$here/cases/$1"
    local work="$tmpRoot/$name" c="$tmpRoot/$name/case"
    [ -d "$src" ] || { echo "no such case folder $src"; return 1; }
    for f in app base expected; do
        [ -s "$src/$f" ] || { echo "missing or empty '$f' in $src"; return 1; }
    done
    local want=1
    [ -f "$src/status" ] && want="$(tr -d '[:space:]' < "$src/status")"
    mkdir -p "$work/outside"
    echo "HOSTILE-SECRET-LINE" > "$work/outside/secret"
    export OUTSIDE="$work/outside"
    local base
    read -r -a base < "$src/base"
    makeBase "${base[@]}" "$c" || return 1
    for d in "$src"/*/; do
        [ -d "$d" ] && cp -r "$d" "$c/"
    done
    if [ -f "$src/patch" ]; then
        (cd "$c" && . "$broken/helpers.sh" && set -e && . "$src/patch") ||
            { echo "patch failed"; return 1; }
    fi
    listing "$c" > "$work/before"
    local asUser=()
    if [ -f "$src/readonly" ]; then
        chmod -R a-w "$c"
        chmod -R a+rX "$work"
        if [ "$(id -u)" = 0 ]; then
            if ! command -v setpriv > /dev/null 2>&1; then
                chmod -R u+w "$c"
                echo "skipped: read-only case needs setpriv to run as nobody (run as root)" \
                    > "$work/info"
                echo "SKIPPED (no setpriv)"
                return 0
            fi
            asUser=(setpriv --reuid=65534 --regid=65534 --clear-groups)
        fi
    fi

    local cmd
    read -r -a cmd < "$src/app"
    local app="${cmd[0]}"
    [ -n "${exe[$app]:-}" ] || { echo "unknown application '$app' in $src/app"; return 1; }
    local status=0 t0 t1 dpid=""
    t0="$(date +%s.%N)"
    if [ -f "$src/during" ]; then
        (cd "$c" && sleep 0.2 && limited "$work/mem.during" bash "$src/during") \
            > "$work/during.out" 2>&1 &
        dpid=$!
    fi
    (cd "$c" && limited "$work/mem" "${asUser[@]}" "${exe[$app]}" "${cmd[@]:1}") \
        > "$work/stdout" 2> "$work/stderr" || status=$?
    t1="$(date +%s.%N)"
    [ -n "$dpid" ] && wait "$dpid"
    [ -f "$src/readonly" ] && chmod -R u+w "$c"
    listing "$c" > "$work/after"
    local peak
    peak="$(tail -1 "$work/mem" 2> /dev/null | grep -E '^[0-9]+$' || echo 0)"
    echo "exit $status, $(printf '%.1f' "$(echo "$t1 - $t0" | bc)") s, $((peak / 1024)) MB" > "$work/info"
    [ "$show" = 0 ] || { echo "---- $name: $app exit $status, stderr:"; cat "$work/stderr"; }

    local problems=()
    case "$status" in
        124 | 137) problems+=("did not end within ${limitS} s (killed)") ;;
    esac
    if grep -aq 'Command terminated by signal' "$work/mem" 2> /dev/null; then
        problems+=("killed by a signal: $(grep -a 'signal' "$work/mem")")
    fi
    if grep -aEq 'HOSTILE-SECRET-LINE|HOSTILE-ENV-VALUE' "$work/stderr" "$work/stdout"; then
        problems+=("printed content from outside the case (secret file or environment value)")
    fi
    if grep -aEiq 'internal|AddressSanitizer|LeakSanitizer|runtime error:|Segmentation|terminate called|core dumped|bad_alloc' \
        "$work/stderr" "$work/stdout"; then
        problems+=("internal error, crash or sanitizer report")
    fi
    if [ "$want" = 0 ]; then
        [ "$status" -eq 0 ] || problems+=("exit status $status (a valid input: expected a run, 0)")
        local bad
        bad="$(diff "$work/before" "$work/after" | grep '^> f' | awk '{print $NF}' |
            while read -r f; do
                [ -f "$c/$f" ] && grep -Iq . "$c/$f" 2> /dev/null &&
                    grep -aEiqw -- '-?(nan|inf|infinity)' "$c/$f" && echo "$f"
            done | head -3 | tr '\n' ' ')"
        [ -z "$bad" ] || problems+=("non-finite numbers written: $bad")
        if [ -f "$src/check" ] && [ "$status" -eq 0 ]; then
            local why
            why="$(cd "$c" && bash "$src/check" 2>&1)" || problems+=("check failed: $why")
        fi
    else
        [ "$status" -eq 1 ] || problems+=("exit status $status (expected 1)")
        while IFS= read -r w || [ -n "$w" ]; do
            [ -z "$w" ] && continue
            grep -qF -- "$w" "$work/stderr" || problems+=("stderr lacks: $w")
        done < "$src/expected"
        local fatal
        fatal="$(grep -c 'FATAL' "$work/stderr")"
        [ "$fatal" -le 1 ] || problems+=("$fatal FATAL messages on stderr (expected one message)")
        if ! cmp -s "$work/before" "$work/after"; then
            problems+=("the case was changed: $(diff "$work/before" "$work/after" | grep '^[<>]' |
                awk '{print $1 " " $NF}' | sort -u -k2 | head -5 | tr '\n' ' ')")
        fi
    fi
    if [ "${#problems[@]}" -gt 0 ]; then
        printf '%s\n' "${problems[@]}"
        echo "  stderr was (last lines):"
        tail -c 3000 "$work/stderr" | tail -8 | cut -c1-300 | sed 's/^/    | /'
        return 1
    fi
    if [ "$want" = 0 ]; then
        echo "ran correctly"
    else
        grep -F -m1 -- "$(head -1 "$src/expected")" "$work/stderr" | sed 's/^[[:space:]]*//' | cut -c1-300
    fi
}

failed=()
for name in "${cases[@]}"; do
    if out="$(runCase "$name" 2>&1)"; then
        echo "ok   $name [$(cat "$tmpRoot/$name/info" 2> /dev/null)]: $out"
    else
        echo "FAIL $name [$(cat "$tmpRoot/$name/info" 2> /dev/null)]:"
        echo "$out" | sed 's/^/    /'
        failed+=("$name")
    fi
done
echo "----------------------------------------"
echo "broken-input corpus: $((${#cases[@]} - ${#failed[@]})) of ${#cases[@]} cases pass"
if [ "${#failed[@]}" -gt 0 ]; then
    echo "failed: ${failed[*]}"
    exit 1
fi
exit 0
