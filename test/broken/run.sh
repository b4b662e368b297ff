#!/usr/bin/env bash
#------------------------------------------------------------------------------
# Broken-input corpus: every case must fail cleanly with its expected message.
#
#   test/broken/run.sh [-jumpGenerate EXE] [-wcsphFoam EXE] [-jumpSample EXE]
#                      [-particlesToVTK EXE] [-show] [-keep] [CASE ...]
#
# CASE is a folder name under test/broken/cases/ (default: all of them). The applications
# are taken from the options, else from PATH, else from <project>/bin.
#
# A case folder holds
#   app       the command line to run, e.g. "wcsphFoam" or "jumpSample -time 0"
#   base      "tank" or "channel" (a base case of test/broken/base/), then optional words:
#             dicts (do not run jumpGenerate), ascii (writeFormat ascii before jumpGenerate),
#             run (also run wcsphFoam to endTime before breaking the case)
#   expected  the substring(s) that must appear on stderr, one per line (file:line: keyword:
#             message where a file and line exist)
#   system/ constant/ 0/ ...   optional files copied over the base case
#   patch     optional bash script run inside the case (test/broken/helpers.sh is sourced)
# and passes when the application
#   - exits with status 1 (not 0, not 2 = internal error, not a signal or a core dump),
#   - prints every expected line on stderr, at most one "FATAL" message, and no
#     'internal', sanitizer, 'Segmentation' or 'terminate called' text,
#   - leaves the case exactly as it was (a listing with sizes and md5 sums, before/after).
# -show prints each case's stderr (to write a new 'expected'); -keep keeps the temp folder.
#------------------------------------------------------------------------------
set -uo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
project="$(cd "$here/../.." && pwd)"

# Waiting OpenMP threads sleep instead of spinning: ctest runs tests side by side.
export OMP_WAIT_POLICY="${OMP_WAIT_POLICY:-passive}"

declare -A exe=()
show=0
keep=0
cases=()
while [ "$#" -gt 0 ]; do
    case "$1" in
        -jumpGenerate | -wcsphFoam | -jumpSample | -particlesToVTK)
            exe[${1#-}]="${2:?$1 needs a path}"
            shift
            ;;
        -show) show=1 ;;
        -keep) keep=1 ;;
        -h | -help | --help) sed -n '3,27p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
        -*) echo "run.sh: unknown option '$1'" >&2; exit 2 ;;
        *) cases+=("$1") ;;
    esac
    shift
done
for app in jumpGenerate wcsphFoam jumpSample particlesToVTK; do
    if [ -z "${exe[$app]:-}" ]; then
        exe[$app]="$(command -v "$app" 2> /dev/null || echo "$project/bin/$app")"
    fi
    # The applications run inside the case folders: make the paths absolute.
    case "${exe[$app]}" in
        /*) ;;
        *) exe[$app]="$PWD/${exe[$app]}" ;;
    esac
done
if [ "${#cases[@]}" -eq 0 ]; then
    for d in "$here"/cases/*/; do
        cases+=("$(basename "$d")")
    done
fi

tmpRoot="$(mktemp -d "${TMPDIR:-/tmp}/wcsph-broken.XXXXXX")"
if [ "$keep" = 0 ]; then
    trap 'rm -rf "$tmpRoot"' EXIT
else
    echo "temporary folder: $tmpRoot"
fi

# listing DIR: every path with its type, size and (files) md5 sum, sorted.
listing() {
    (cd "$1" && find . -printf '%y %s %p\n' | sort -k3 && find . -type f -print0 | sort -z |
        xargs -0 -r md5sum)
}

# makeBase NAME OPTIONS... DEST: a base case, generated (unless 'dicts') and run ('run').
makeBase() {
    local name="$1" dest="${!#}" opts=" ${*:2:$#-2} "
    [ -d "$here/base/$name" ] || { echo "unknown base '$name'"; return 1; }
    mkdir -p "$dest"
    cp -r "$here/base/$name/system" "$here/base/$name/constant" "$dest/"
    if [[ "$opts" == *" ascii "* ]]; then
        sed -i -E 's/^writeFormat[[:space:]].*/writeFormat     ascii;/' "$dest/system/controlDict"
    fi
    if [[ "$opts" != *" dicts "* ]]; then
        (cd "$dest" && "${exe[jumpGenerate]}" > log.jumpGenerate 2>&1) ||
            { echo "base '$name': jumpGenerate failed"; cat "$dest/log.jumpGenerate"; return 1; }
        rm -f "$dest/log.jumpGenerate"
    fi
    if [[ "$opts" == *" run "* ]]; then
        (cd "$dest" && "${exe[wcsphFoam]}" > log.wcsphFoam 2>&1) ||
            { echo "base '$name': wcsphFoam failed"; tail "$dest/log.wcsphFoam"; return 1; }
        rm -f "$dest/log.wcsphFoam"
    fi
}

# runCase NAME: prints the reason and returns 1 on failure.
runCase() {
    local name="$1" src="$here/cases/$1"
    local work="$tmpRoot/$name" c="$tmpRoot/$name/case"
    [ -d "$src" ] || { echo "no such case folder $src"; return 1; }
    for f in app base expected; do
        [ -s "$src/$f" ] || { echo "missing or empty '$f' in $src"; return 1; }
    done
    mkdir -p "$work"
    local base
    read -r -a base < "$src/base"
    makeBase "${base[@]}" "$c" || return 1
    for d in "$src"/*/; do
        [ -d "$d" ] && cp -r "$d" "$c/"
    done
    if [ -f "$src/patch" ]; then
        (cd "$c" && . "$here/helpers.sh" && set -e && . "$src/patch") ||
            { echo "patch failed"; return 1; }
    fi
    listing "$c" > "$work/before"

    local cmd
    read -r -a cmd < "$src/app"
    local app="${cmd[0]}"
    [ -n "${exe[$app]:-}" ] || { echo "unknown application '$app' in $src/app"; return 1; }
    local status=0
    (cd "$c" && exec "${exe[$app]}" "${cmd[@]:1}") > "$work/stdout" 2> "$work/stderr" ||
        status=$?
    listing "$c" > "$work/after"
    [ "$show" = 0 ] || { echo "---- $name: $app exit $status, stderr:"; cat "$work/stderr"; }

    local problems=()
    [ "$status" -eq 1 ] || problems+=("exit status $status (expected 1)")
    while IFS= read -r want || [ -n "$want" ]; do
        [ -z "$want" ] && continue
        grep -qF -- "$want" "$work/stderr" || problems+=("stderr lacks: $want")
    done < "$src/expected"
    local fatal
    fatal="$(grep -c 'FATAL' "$work/stderr")"
    # One message: the FATAL block of the application runner (core/Application), which
    # argument errors (bad -time range, unknown option) get too.
    [ "$fatal" -le 1 ] || problems+=("$fatal FATAL messages on stderr (expected one message)")
    if grep -Eiq 'internal|AddressSanitizer|LeakSanitizer|runtime error:|Segmentation|terminate called|core dumped' \
        "$work/stderr" "$work/stdout"; then
        problems+=("internal error, crash or sanitizer report")
    fi
    if ! cmp -s "$work/before" "$work/after"; then
        problems+=("the case was changed: $(diff "$work/before" "$work/after" | grep '^[<>]' |
            awk '{print $1 " " $NF}' | sort -u -k2 | head -5 | tr '\n' ' ')")
    fi
    if [ "${#problems[@]}" -gt 0 ]; then
        printf '%s\n' "${problems[@]}"
        echo "  stderr was:"
        sed 's/^/    | /' "$work/stderr" | head -20
        return 1
    fi
    echo "$(grep -F -m1 -- "$(head -1 "$src/expected")" "$work/stderr" | sed 's/^[[:space:]]*//')"
}

failed=()
for name in "${cases[@]}"; do
    if out="$(runCase "$name" 2>&1)"; then
        echo "ok   $name: $out"
    else
        echo "FAIL $name:"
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
