#!/usr/bin/env bash
# The checker must catch the one upward include of fixture/src (a kernel header that includes
# a wall header), name its file and line, pass the downward one, and exit 1.
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
out="$(bash "$here/checkLayers.sh" "$here/fixture/src")"
status=$?
echo "$out"
[ "$status" -eq 1 ] || { echo "FAIL: exit status $status, expected 1"; exit 1; }
[ "$(grep -c 'not below' <<< "$out")" -eq 1 ] || { echo "FAIL: expected exactly one offence"; exit 1; }
grep -q 'src/sph/kernels/Kernel.hpp:4: sph/kernels includes boundaries/walls/Walls.hpp' <<< "$out" ||
    { echo "FAIL: the offence is not named with its file and line"; exit 1; }
echo "PASS"
