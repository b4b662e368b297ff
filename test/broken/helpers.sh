# Helpers for the 'patch' scripts of the broken-input corpus (sourced by run.sh, which runs
# each patch inside the case directory). Plain bash and coreutils only: no python.

# setEntry FILE KEY VALUE: replace the top-level entry 'KEY ...;' by 'KEY VALUE;' (keeps the
# line, so the line numbers of the base dictionaries stay valid). Fails when KEY is absent.
setEntry() {
    local file="$1" key="$2" value="$3"
    grep -Eq "^${key}[[:space:]]" "$file" || { echo "setEntry: no '$key' in $file" >&2; return 1; }
    sed -i -E "s|^${key}[[:space:]].*|${key} ${value};|" "$file"
}

# dataOffset FILE: byte offset of the first value of a binary field file (after "N\n(").
dataOffset() {
    local hit
    hit="$(grep -a -b -m1 -E '^[0-9]+$' "$1")" || { echo "dataOffset: no count in $1" >&2; return 1; }
    local at="${hit%%:*}" count="${hit#*:}"
    echo $((at + ${#count} + 2))
}

# fieldCount FILE: the count N of a field file.
fieldCount() {
    grep -a -m1 -E '^[0-9]+$' "$1"
}

# putBytes FILE OFFSET 'printf-escapes': overwrite bytes in place, e.g. a NaN double:
#   putBytes 0/particles/rho "$(dataOffset 0/particles/rho)" '\x00\x00\x00\x00\x00\x00\xf8\x7f'
putBytes() {
    # shellcheck disable=SC2059
    printf "$3" | dd of="$1" bs=1 seek="$2" conv=notrunc status=none
}

# truncateTo FILE BYTES: cut the file after BYTES bytes.
truncateTo() {
    truncate -s "$2" "$1"
}

# asciiValueLine FILE INDEX: the line number of value INDEX (0-based) of an ascii field file
# written by the tools (the count line, then '(' alone, then one value per line).
asciiValueLine() {
    local countLine
    countLine="$(grep -a -n -m1 -E '^[0-9]+$' "$1" | cut -d: -f1)"
    echo $((countLine + 2 + $2))
}

# setAsciiValue FILE INDEX TEXT: replace value INDEX of an ascii field file by TEXT.
setAsciiValue() {
    local line
    line="$(asciiValueLine "$1" "$2")"
    sed -i "${line}s|.*|$3|" "$1"
}

# firstIndexOfKind DIR KIND: index of the first particle of kind KIND (0 fluid, 1 wall,
# 2 inlet, 3 outlet) in the ascii kind file of DIR.
firstIndexOfKind() {
    local first
    first="$(asciiValueLine "$1/kind" 0)"
    awk -v first="$first" -v k="$2" 'NR >= first && $1 == k { print NR - first; exit }' "$1/kind"
}
