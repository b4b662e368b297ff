#!/usr/bin/env bash
#------------------------------------------------------------------------------
# checkLayers.sh [SRC_DIR [LAYERS_FILE]]: fail when a file under src/ includes a layer above
# its own, i.e. a project header ("dir/.../File.hpp") of a layer that layers.txt does not
# allow for the including file's layer. Also fails on a src/ folder that no layer covers, so
# that a new library has to be placed in the map. Prints one line per offending include:
#   src/sph/kernels/Kernels.hpp:12: sph/kernels includes boundaries/walls/GhostWalls.hpp
#------------------------------------------------------------------------------
set -uo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
src="${1:-$here/../../src}"
layersFile="${2:-$here/layers.txt}"
src="$(cd "$src" && pwd)" || exit 2

declare -A allowed=()
layers=()
while IFS= read -r line; do
    line="${line%%#*}"
    [[ "$line" =~ ^[[:space:]]*$ ]] && continue
    name="${line%%:*}"
    name="${name//[[:space:]]/}"
    allowed[$name]=" $name ${line#*:} "
    layers+=("$name")
done < "$layersFile"

# layerOf PATH (relative to src/): the longest layer that is a prefix of PATH, or "".
layerOf() {
    local p="$1" best="" l
    for l in "${layers[@]}"; do
        if [[ "$p" == "$l/"* && ${#l} -gt ${#best} ]]; then
            best="$l"
        fi
    done
    printf '%s' "$best"
}

bad=0
checked=0
while IFS= read -r -d '' file; do
    rel="${file#"$src"/}"
    own="$(layerOf "$rel")"
    if [ -z "$own" ]; then
        echo "src/$rel: in no layer of $(basename "$layersFile")"
        bad=$((bad + 1))
        continue
    fi
    checked=$((checked + 1))
    n=0
    while IFS= read -r text; do
        n=$((n + 1))
        [[ "$text" =~ ^[[:space:]]*#[[:space:]]*include[[:space:]]*\"([^\"]+)\" ]] || continue
        inc="${BASH_REMATCH[1]}"
        [[ "$inc" == */* ]] || continue # a header of the same folder
        target="$(layerOf "$inc")"
        if [ -z "$target" ]; then
            # Relative to the file's own folder (e.g. "detail/X.hpp")?
            [ -e "$(dirname "$file")/$inc" ] && continue
            echo "src/$rel:$n: includes $inc, which is in no layer"
            bad=$((bad + 1))
        elif [[ "${allowed[$own]}" != *" $target "* ]]; then
            echo "src/$rel:$n: $own includes $inc (layer $target, not below $own)"
            bad=$((bad + 1))
        fi
    done < "$file"
done < <(find "$src" -type f \( -name '*.hpp' -o -name '*.cpp' -o -name '*.tpp' -o -name '*.h' \) -print0 | sort -z)

if [ "$bad" -gt 0 ]; then
    echo "checkLayers: $bad include(s) against the layer map ($checked files checked)"
    exit 1
fi
echo "checkLayers: $checked files, every include points down or sideways within its layer"
