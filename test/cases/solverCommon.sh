# Helpers shared by the solver*.sh case tests (sourced, not run): tiny cases built with
# jumpGenerate in a temporary folder, checks of time folders, bitwise comparisons.
# The scripts take the binaries as arguments (CMake passes $<TARGET_FILE:...>).
set -euo pipefail

fail() {
    echo "FAIL: $*" >&2
    exit 1
}

# ctest runs two tests at once on 2 cores: OpenMP threads that spin while they wait make
# the solver 10-20 times slower when the cores are shared (measured: fullJump at dx 4 mm,
# 2.6 s active against 0.15 s passive). Let waiting threads sleep.
export OMP_WAIT_POLICY="${OMP_WAIT_POLICY:-passive}"

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
project="$(cd "$here/../.." && pwd)"
brokenBase="$project/test/broken/base"

tmpDir="$(mktemp -d "${TMPDIR:-/tmp}/wcsph-solver.XXXXXX")"
trap "${WCSPH_KEEP_TMP:+:} rm -rf \"$tmpDir\"" EXIT

# setEntry FILE KEY VALUE: replace (or append) the top-level entry 'KEY ...;'.
setEntry() {
    if grep -Eq "^$2[[:space:]]" "$1"; then
        sed -i -E "s|^$2[[:space:]].*|$2 $3;|" "$1"
    else
        echo "$2 $3;" >> "$1"
    fi
}

# makeCase BASE DEST: the dictionaries of a base case, 'tank' or 'channel' of
# test/broken/base/, or a tutorial folder (a path).
makeCase() {
    local src="$1"
    [ -d "$src" ] || src="$brokenBase/$1"
    [ -d "$src/system" ] || fail "no case dictionaries in $src"
    mkdir -p "$2"
    cp -r "$src/system" "$src/constant" "$2/"
    rm -f "$2/constant/particleProperties" "$2"/system/*.orig "$2"/constant/*.orig
}

# generate CASE: jumpGenerate, must succeed.
generate() {
    "$jumpGenerate" -case "$1" > "$1/log.jumpGenerate" 2>&1 ||
        { cat "$1/log.jumpGenerate"; fail "jumpGenerate failed in $1"; }
}

# solve CASE [ARGS...]: wcsphFoam to the end, must succeed and print End.
solve() {
    local c="$1"
    shift
    "$wcsphFoam" -case "$c" "$@" > "$c/log.wcsphFoam" 2>&1 ||
        { tail -20 "$c/log.wcsphFoam"; fail "wcsphFoam failed in $c"; }
    grep -qx 'End' "$c/log.wcsphFoam" || fail "no End in $c/log.wcsphFoam"
}

# timeFolders CASE: the numeric time folders, sorted by value.
timeFolders() {
    (cd "$1" && ls -d -- */ 2> /dev/null | tr -d / |
        grep -E '^[+]?[0-9]*\.?[0-9]+([eE][-+]?[0-9]+)?$' | sort -g) || true
}

# latestTime CASE
latestTime() {
    timeFolders "$1" | tail -1
}

# fieldCount FILE: the count N of a field file (ascii or binary).
fieldCount() {
    grep -a -m1 -E '^[0-9]+$' "$1"
}

# checkTimeFolder CASE FOLDER [TIME]: complete (every field file, equal counts, each file
# ending with the writer's footer line, uniform/time naming TIME, by default the folder's
# name). One awk for the whole folder.
checkTimeFolder() {
    local d="$1/$2" f files=() name="${3:-$2}"
    [ -f "$d/uniform/time" ] || fail "$2: no uniform/time"
    grep -Eq "^name[[:space:]]+\"$name\";" "$d/uniform/time" ||
        fail "$2: uniform/time does not name the time $name"
    for f in positions U rho p mass kind id mirror; do
        [ -f "$d/particles/$f" ] || fail "$2: no particles/$f"
        files+=("$d/particles/$f")
    done
    local problem
    problem="$(LC_ALL=C awk '
        FNR == 1 { if (NR > 1) { finish(); done = 0 } count = ""; last = "" }
        count == "" && /^[0-9]+$/ { count = $0 }
        { if (length($0) > 0) last = $0 }
        function finish() {
            if (done) { return }
            done = 1
            if (count == "") { print prev ": no count"; exit }
            if (n != "" && count != n) { print prev ": " count " values, positions " n; exit }
            n = count
            if (last !~ /^\/\/ \*\*\*/) { print prev ": cut (no footer line)"; exit }
        }
        { prev = FILENAME }
        END { finish() }' "${files[@]}")"
    [ -z "$problem" ] || fail "$2: $problem"
}

# sameFields CASE_A CASE_B TIME: every file of TIME/particles and the values of
# TIME/uniform/time bitwise equal.
sameFields() {
    local a="$1/$3" b="$2/$3" f
    [ -d "$a/particles" ] && [ -d "$b/particles" ] || fail "time $3 missing in $1 or $2"
    for f in "$a"/particles/*; do
        cmp -s "$f" "$b/particles/$(basename "$f")" ||
            { echo "differs: $3/particles/$(basename "$f")"; return 1; }
    done
    for k in value index deltaT deltaT0; do
        [ "$(grep -E "^$k[[:space:]]" "$a/uniform/time")" = \
          "$(grep -E "^$k[[:space:]]" "$b/uniform/time")" ] ||
            { echo "differs: $3/uniform/time $k"; return 1; }
    done
    if [ -f "$a/uniform/buffers" ]; then
        cmp -s <(grep -v '^ *location' "$a/uniform/buffers") \
               <(grep -v '^ *location' "$b/uniform/buffers") ||
            { echo "differs: $3/uniform/buffers"; return 1; }
    fi
    return 0
}

# closeFields CASE_A CASE_B TIME RTOL: ascii fields of TIME equal value by value to within
# RTOL times the largest magnitude of the field (the values between "(" and ")" lines).
closeFields() {
    local a="$1/$3/particles" b="$2/$3/particles" f worst
    for f in positions U rho p mass kind id; do
        worst="$(paste "$a/$f" "$b/$f" | LC_ALL=C awk -F'\t' -v tol="$4" '
            function nums(s, out,   n, i, t) {
                gsub(/[()]/, " ", s)
                n = split(s, t, " ")
                for (i = 1; i <= n; i++) { out[i] = t[i] + 0 }
                return n
            }
            !inside { if ($1 != $2) { print "header differs: " $1; bad = 1; exit }
                      if ($1 == "(") { inside = 1 }
                      next }
            $1 == ")" { inside = 0; next }
            {
                na = nums($1, x); nb = nums($2, y)
                if (na != nb || na == 0) { print "layout differs: " $1 " / " $2; bad = 1; exit }
                for (i = 1; i <= na; i++) {
                    d = x[i] - y[i]; if (d < 0) { d = -d }
                    if (d > diff) { diff = d }
                    m = x[i] < 0 ? -x[i] : x[i]; if (m > big) { big = m }
                }
            }
            END { if (!bad) { if (diff > tol * big) { print "max difference " diff " > " tol " x " big }
                              else { print "ok " diff + 0 " of " big } } }')"
        case "$worst" in
            ok*) echo "    $3/particles/$f: largest difference ${worst#ok }" ;;
            *) echo "$3/particles/$f: $worst"; return 1 ;;
        esac
    done
    return 0
}
