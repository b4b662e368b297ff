#!/usr/bin/env bash
# Case test: a tutorial's 'Allrun -test' through the real applications (jumpGenerate,
# wcsphFoam, jumpSample), in a copy of the tutorial and a stand-in project folder whose bin/
# holds the freshly built binaries. Checks that every step ran to 'End', that the report was
# written, and (with -check) that jumpSample -check passes the report's targets.
#   runTutorial.sh PROJECT_DIR TUTORIAL_DIR JUMPGENERATE WCSPHFOAM JUMPSAMPLE PARTICLESTOVTK [-check]
set -u
project="${1:?project folder}"
tutorial="${2:?tutorial folder}"
shift 2
tmpDir=$(mktemp -d)
trap 'rm -rf "$tmpDir"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

mkdir -p "$tmpDir/project/etc" "$tmpDir/project/bin"
cp "$project/etc/bashrc" "$project/etc/RunFunctions" "$project/etc/throughput" "$tmpDir/project/etc/"
for b in "$1" "$2" "$3" "$4"; do
    ln -s "$(readlink -f "$b")" "$tmpDir/project/bin/$(basename "$b")"
done
check="${5:-}"
export WCSPH_PROJECT_DIR="$tmpDir/project"
export PATH="$tmpDir/project/bin:/usr/bin:/bin"
export OMP_NUM_THREADS="${OMP_NUM_THREADS:-1}"
c="$tmpDir/case"
cp -r "$tutorial" "$c"
(cd "$c" && ./Allclean > /dev/null 2>&1)

if ! "$c/Allrun" -test > "$tmpDir/allrun.log" 2>&1; then
    cat "$tmpDir/allrun.log"
    for l in "$c"/log.*; do echo "== $l"; tail -20 "$l"; done
    fail "Allrun -test failed"
fi
for app in jumpGenerate wcsphFoam; do
    [ -f "$c/log.$app" ] || fail "no log.$app"
    tail -5 "$c/log.$app" | grep -q '^End' || { tail -20 "$c/log.$app"; fail "$app did not end"; }
done
[ -f "$c/log.jumpSample" ] || fail "no log.jumpSample"
[ -f "$c/postProcessing/jumpSample/report.dat" ] || fail "no report.dat"
grep -q 'particle-steps/s' "$c/log.wcsphFoam" || fail "no throughput summary"
# ParaView files from the written times.
"$tmpDir/project/bin/particlesToVTK" -case "$c" > "$tmpDir/vtk.log" 2>&1 ||
    { cat "$tmpDir/vtk.log"; fail "particlesToVTK failed"; }
[ -f "$c/VTK/particles.pvd" ] || fail "no VTK/particles.pvd"
if [ "$check" = "-check" ]; then
    if ! "$tmpDir/project/bin/jumpSample" -case "$c" -check -noPlots > "$tmpDir/check.log" 2>&1; then
        cat "$tmpDir/check.log"
        fail "jumpSample -check: a target failed"
    fi
fi
echo "PASS: $(basename "$tutorial") Allrun -test"
