#!/usr/bin/env bash
# Writes the case folders of test/hostile/cases/ (the folders are committed; this script is
# how they were made: rerun it after editing a case here). Usage: make-cases.sh
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
C="$here/cases"
rm -rf "$C"
mkdir -p "$C"
# mk NAME APP BASE EXPECTED PATCH [STATUS]
mk() {
    local d="$C/$1"
    mkdir -p "$d"
    printf '%s\n' "$2" > "$d/app"
    printf '%s\n' "$3" > "$d/base"
    printf '%s\n' "$4" > "$d/expected"
    [ -n "${5:-}" ] && printf '%s\n' "$5" > "$d/patch"
    [ -n "${6:-}" ] && printf '%s\n' "$6" > "$d/status"
    return 0
}
JG=system/jumpGenerateDict
CD=system/controlDict
SS=system/sphSchemes
PP=constant/physicalProperties
PRP=constant/particleProperties

# ===================== 1. sizes that overflow =====================
mk jumpGenerate-tankLength1e300 jumpGenerate "tank dicts" \
"$JG:13: length: length 1e+300 m at dx = 0.01 gives about 1e+303 particles, more than the limit 5e+07 (check dx and length)" \
"setEntry $JG length 1e300"
mk jumpGenerate-tankLength3e7 jumpGenerate "tank dicts" \
"$JG:13: length: length 3e+07 m at dx = 0.01 gives about 1.1e+11 particles, more than the limit 5e+07 (check dx and length)" \
"setEntry $JG length 3e7"
mk jumpGenerate-channelLength1e12 jumpGenerate "channel dicts" \
"$JG:13: length: length 1e+12 m at dx = 0.004 gives about 3.6e+15 particles, more than the limit 5e+07 (check dx and length)" \
"setEntry $JG length 1e12"
mk jumpGenerate-channelLength1e300 jumpGenerate "channel dicts" \
"$JG:13: length: length 1e+300 m at dx = 0.004 gives about" \
"setEntry $JG length 1e300"
mk jumpGenerate-nWallLayers2e9 jumpGenerate "tank dicts" \
"$JG:11: nWallLayers: 2000000000 wall layers give about 4e+18 particles, more than the limit 5e+07 (a few layers cover the kernel: 4 at hByDx 1.33)" \
"setEntry $JG nWallLayers 2000000000"
mk jumpGenerate-nWallLayers1e6 jumpGenerate "tank dicts" \
"$JG:11: nWallLayers: 1000000 wall layers give about 1e+12 particles, more than the limit 5e+07" \
"setEntry $JG nWallLayers 1000000"
mk jumpGenerate-nWallLayersBeyondInt jumpGenerate "tank dicts" \
"$JG:11: nWallLayers: integer out of range: '10000000000'" \
"setEntry $JG nWallLayers 10000000000"
mk jumpGenerate-nWallLayersFraction jumpGenerate "tank dicts" \
"$JG:11: nWallLayers: expected an integer, found '2.5'" \
"setEntry $JG nWallLayers 2.5"
mk jumpGenerate-inflowLayers2e9 jumpGenerate "channel dicts" \
"$JG:27: layers: 2000000000 inflow layers give about" \
"sed -i -E '27s/layers.*/layers 2000000000;/' $JG"
mk jumpGenerate-outflowLayers1e9 jumpGenerate "channel dicts" \
"$JG:31: layers: 1000000000 outflow layers give about" \
"sed -i -E '31s/layers.*/layers 1000000000;/' $JG"
mk jumpGenerate-channelNWallLayers2e9 jumpGenerate "channel dicts" \
"$JG:11: nWallLayers: 2000000000 wall layers give about" \
"setEntry $JG nWallLayers 2000000000"
mk jumpGenerate-dx1e-300 jumpGenerate "tank dicts" \
"$JG:10: dx: dx = 1e-300 over a length of 0.1 m and walls 0.08 m high gives about 8e+597 particles, more than the limit 5e+07 (check dx and length)" \
"setEntry $JG dx 1e-300"
mk jumpGenerate-dx1e-7 jumpGenerate "tank dicts" \
"$JG:10: dx: dx = 1e-07 over a length of 0.1 m and walls 0.08 m high gives about 8.0001e+11 particles, more than the limit 5e+07 (check dx and length)" \
"setEntry $JG dx 1e-7"
mk jumpGenerate-dxDenormal jumpGenerate "channel dicts" \
"$JG:10: dx: dx = 4.94066e-324 over a length of 0.2 m and a depth of 0.0420536 m gives about" \
"setEntry $JG dx 4.9e-324"
mk jumpGenerate-dx1e300 jumpGenerate "tank dicts" \
"$JG:14: depth: depth 0.05 holds no particle row at dx = 1e+300 (it must exceed dx/2)" \
"setEntry $JG dx 1e300"
mk jumpGenerate-dxHugeExponent jumpGenerate "tank dicts" \
"$JG:10: dx: number out of range: '1e99999'" \
"setEntry $JG dx 1e99999"
mk jumpGenerate-dxNegativeZero jumpGenerate "tank dicts" \
"$JG:10: dx: must be greater than 0, found -0" \
"setEntry $JG dx -0"
mk jumpGenerate-depth1e300 jumpGenerate "tank dicts" \
"$JG:14: depth: depth 1e+300 m at dx = 0.01 gives about 1e+302 particles, more than the limit 5e+07" \
"setEntry $JG depth 1e300; sed -i '/^wallHeight/d' $JG"
mk jumpGenerate-wallHeight1e300 jumpGenerate "tank dicts" \
"$JG:15: wallHeight: walls 1e+300 m high at dx = 0.01 give about 1.8e+303 particles, more than the limit 5e+07 (check wallHeight)" \
"setEntry $JG wallHeight 1e300"
mk jumpGenerate-channelHeight1e300 jumpGenerate "channel dicts" \
"$JG:14: height: 1e+300 m at dx = 0.004 gives a cell grid of about 1e+302 rows, more than the limit" \
"setEntry $JG height 1e300"
mk jumpGenerate-upstreamDepth1e300 jumpGenerate "channel dicts" \
"$JG:17: depth: depth 1e+300 m at dx = 0.004 gives about" \
"sed -i -E '18s/depth.*/depth 1e300;/' $JG; sed -i '/^height/d' $JG"
mk jumpGenerate-writePrecision1e9 jumpGenerate "tank dicts ascii" \
"$CD:21: writePrecision: must be in 1..17, found 1000000000" \
"setEntry $CD writePrecision 1000000000"
mk jumpGenerate-writePrecisionBeyondInt jumpGenerate "tank dicts ascii" \
"$CD:21: writePrecision: integer out of range: '99999999999'" \
"setEntry $CD writePrecision 99999999999"
mk jumpGenerate-timePrecisionBeyondInt jumpGenerate "tank dicts" \
"$CD:23: timePrecision: must be in 1..17, found 4294967297" \
"setEntry $CD timePrecision 4294967297"

# ===================== 2. values that are not physical (jumpGenerate) =====================
mk jumpGenerate-rho01e300 jumpGenerate "tank dicts" \
"$PP:9: rho0: 1e+300 kg/m3 is outside the range 1 .. 1e+05 kg/m3" \
"setEntry $PP rho0 1e300"
mk jumpGenerate-rho01e-300 jumpGenerate "tank dicts" \
"$PP:9: rho0: 1e-300 kg/m3 is outside the range 1 .. 1e+05 kg/m3" \
"setEntry $PP rho0 1e-300"
mk jumpGenerate-gHuge jumpGenerate "tank dicts" \
"$PP:10: g: |g| = 1e+300 m/s2 is outside the range 0.01 .. 1000 m/s2" \
"setEntry $PP g '(0 -1e300)'"
mk jumpGenerate-gTiny jumpGenerate "tank dicts" \
"$PP:10: g: |g| = 1e-300 m/s2 is outside the range 0.01 .. 1000 m/s2" \
"setEntry $PP g '(0 -1e-300)'"
mk jumpGenerate-gZero jumpGenerate "tank dicts" \
"$PP:10: g:" \
"setEntry $PP g '(0 0)'"
mk jumpGenerate-gUpward jumpGenerate "tank dicts" \
"$PP:10: g: gravity must point down the y axis (bed at y = 0), e.g. (0 -9.81), found (0 9.81)" \
"setEntry $PP g '(0 9.81)'"
mk jumpGenerate-gNaN jumpGenerate "tank dicts" \
"$PP:10: g:" \
"setEntry $PP g '(0 nan)'"
mk jumpGenerate-nu1e300 jumpGenerate "tank dicts" \
"$PP:11: nu: 1e+300 m2/s is outside the range 0 .. 1 m2/s" \
"setEntry $PP nu 1e300"
mk jumpGenerate-nuNegative jumpGenerate "tank dicts" \
"$PP:11: nu: must not be negative" \
"setEntry $PP nu -1e-6"
mk jumpGenerate-soundSpeedFactor1e300 jumpGenerate "tank dicts" \
"$JG:12: soundSpeedFactor: 1e+300 is outside the range" \
"setEntry $JG soundSpeedFactor 1e300"
mk jumpGenerate-soundSpeedFactor1e-300 jumpGenerate "tank dicts" \
"$JG:12: soundSpeedFactor: 1e-300 is outside the range" \
"setEntry $JG soundSpeedFactor 1e-300"
mk jumpGenerate-c01e300 jumpGenerate "tank dicts" \
"$JG:12: c0: 1e+300 m/s is outside the range" \
"sed -i 's/^soundSpeedFactor.*/c0 1e300;/' $JG"
mk jumpGenerate-upstreamVelocity1e300 jumpGenerate "channel dicts" \
"$JG:19: velocity: 1e+300 m/s is outside the range 0 .. 100 m/s" \
"sed -i -E '19s/velocity.*/velocity 1e300;/' $JG"
mk jumpGenerate-upstreamVelocity1e-300 jumpGenerate "channel dicts" \
"$JG:19: velocity: 1e-300 m/s gives a downstream (Belanger) depth of 0 m: no jump can form (upstream Froude number 2e-300 <= 1)" \
"sed -i -E '19s/velocity.*/velocity 1e-300;/' $JG"
mk jumpGenerate-downstreamVelocity1e300 jumpGenerate "channel dicts" \
"$JG:23: velocity:" \
"sed -i -E '23s/velocity.*/velocity 1e300;/' $JG"
mk jumpGenerate-jumpPositionNaN jumpGenerate "channel dicts" \
"$JG:15: jumpPosition: expected a number, found 'nan'" \
"setEntry $JG jumpPosition nan"

# ===================== 3. inputs that never end (jumpGenerate) =====================
mk jumpGenerate-dictFifo jumpGenerate "tank dicts" \
"$JG: not a regular file (a named pipe)" \
"rm $JG; mkfifo $JG"
mk jumpGenerate-dictDevZero jumpGenerate "tank dicts" \
"$JG: not a regular file (a character device)" \
"rm $JG; ln -s /dev/zero $JG"
mk jumpGenerate-dictDevUrandom jumpGenerate "tank dicts" \
"$JG: not a regular file (a character device)" \
"rm $JG; ln -s /dev/urandom $JG"
mk jumpGenerate-dictDirectory jumpGenerate "tank dicts" \
"$JG: is a directory" \
"rm $JG; mkdir $JG"
mk jumpGenerate-physicalPropertiesFifo jumpGenerate "tank dicts" \
"$PP: not a regular file (a named pipe)" \
"rm $PP; mkfifo $PP"
mk jumpGenerate-includeFifo jumpGenerate "tank dicts" \
"$JG:16: #include: cannot open file 'system/extra'" \
"mkfifo system/extra; echo '#include \"extra\"' >> $JG"
mk jumpGenerate-includeSelf jumpGenerate "tank dicts" \
"$JG:16: #include: recursive include of 'system/jumpGenerateDict'" \
"echo '#include \"jumpGenerateDict\"' >> $JG"
mk jumpGenerate-deepNesting jumpGenerate "tank dicts" \
"$JG:16: a: nesting deeper than 256 levels" \
"{ printf 'deep '; for i in \$(seq 200000); do printf '{ a '; done; } >> $JG"
mk jumpGenerate-hugeDict jumpGenerate "tank dicts" \
"$JG: file 'system/jumpGenerateDict' is larger than 64 MiB" \
"head -c 100000000 /dev/zero | tr '\\0' ' ' >> $JG"

# ===================== 5. stale results =====================
mk jumpGenerate-overwriteLaterTimes "jumpGenerate -overwrite" "tank run" \
"later time folders 0.01 0.02 of the old set-up are present: remove them (or run with -overwrite -clean)" ""

# ===================== 6. a case stays data (includes) =====================
mk jumpGenerate-includeDotDot jumpGenerate "tank dicts" \
"$JG:16: #include \"../../outside/secret\": outside the case" \
"echo '#include \"../../outside/secret\"' >> $JG"
mk jumpGenerate-includeAbsolute jumpGenerate "tank dicts" \
"$JG:16: #include: absolute path outside the case" \
"echo \"#include \\\"\$OUTSIDE/secret\\\"\" >> $JG"
mk jumpGenerate-includeEnvVar jumpGenerate "tank dicts" \
"$JG:16: #include \"\$HOSTILE_SECRET\": environment variables are not expanded in include paths" \
"echo '#include \"\$HOSTILE_SECRET\"' >> $JG"
mk jumpGenerate-includeEnvHOME jumpGenerate "tank dicts" \
"$JG:16: #include \"\$HOME/x\":" \
"echo '#include \"\$HOME/.bashrc\"' >> $JG"
mk jumpGenerate-includeEtcPasswd jumpGenerate "tank dicts" \
"$JG:16: #include \"/etc/passwd\": outside the case" \
"echo '#include \"/etc/passwd\"' >> $JG"
mk jumpGenerate-includeEtc jumpGenerate "tank dicts" \
"$JG:16: #includeEtc: cannot find 'caseDicts/none' in \$WCSPH_PROJECT_DIR/etc or \$WM_PROJECT_DIR/etc" \
"echo '#includeEtc \"caseDicts/none\"' >> $JG"
mk jumpGenerate-includeValueEcho jumpGenerate "tank dicts" \
"$JG:16: #include \"../../outside/dxfile\": outside the case" \
"mkdir -p ../outside; printf 'dx HOSTILE-SECRET-LINE;\\n' > ../outside/dxfile; echo '#include \"../../outside/dxfile\"' >> $JG"

# ===================== 7. clear words (jumpGenerate) =====================
mk jumpGenerate-bom jumpGenerate "tank dicts" \
"$JG:1: byte-order mark (U+FEFF) at the start of the file" \
"printf '\\xef\\xbb\\xbf' | cat - $JG > x && mv x $JG"
mk jumpGenerate-nbspAfterKeyword jumpGenerate "tank dicts" \
"$JG:10: U+00A0 no-break space after 'dx'" \
"sed -i -E 's/^dx[[:space:]]+/dx\\xc2\\xa0/' $JG"
mk jumpGenerate-nulByte jumpGenerate "tank dicts" \
"$JG:10: not a text file (control character 0x00 at byte 173): expected an OpenFOAM dictionary" \
"sed -i -E 's/^dx[[:space:]]+0.01/dx 0.0\\x001/' $JG"
mk jumpGenerate-crlf jumpGenerate "tank dicts" "ran correctly" \
"sed -i 's/\$/\\r/' $JG $PP $CD" 0
mk jumpGenerate-tabs jumpGenerate "tank dicts" "ran correctly" \
"sed -i -E 's/[[:space:]]+/\\t/g' $JG" 0
mk jumpGenerate-noTrailingNewline jumpGenerate "tank dicts" "ran correctly" \
"truncate -s -1 $JG" 0
mk jumpGenerate-emptyFile jumpGenerate "tank dicts" \
"$JG: type: keyword not found in top-level dictionary" \
": > $JG"
mk jumpGenerate-caseIsFile "jumpGenerate -case system/controlDict" "tank dicts" \
"-case: 'system/controlDict' is not a directory" ""
mk jumpGenerate-readOnlyCase jumpGenerate "tank dicts" \
"cannot create directory: Permission denied" ""
touch "$C/jumpGenerate-readOnlyCase/readonly"
mk jumpGenerate-unusedWrongType jumpGenerate "channel dicts" \
"$JG:14: height: expected a number, found 'tall'" \
"setEntry $JG height tall"
mk jumpGenerate-startTimeWord jumpGenerate "tank dicts" \
"$CD:11: startTime: expected a number, found 'abc'" \
"setEntry $CD startTime abc"

# ===================== wcsphFoam: 1/2/3 controlDict, sphSchemes, physics =====================
mk wcsphFoam-endTime1e300 wcsphFoam "tank" \
"$CD:13: endTime: the run to 1e+300 s would need about 4e+303 time steps (dt about 2.5e-04 s), more than the limit" \
"setEntry $CD endTime 1e300"
mk wcsphFoam-writeInterval1e-300 wcsphFoam "tank" \
"$CD:18: writeInterval: 1e-300 s would write about 2e+298 time folders, more than the limit" \
"setEntry $CD writeInterval 1e-300"
mk wcsphFoam-writeIntervalDenormal wcsphFoam "tank" \
"$CD:18: writeInterval: 4.94066e-324 s would write" \
"setEntry $CD writeInterval 4.9e-324"
mk wcsphFoam-writeIntervalTimeStepHuge wcsphFoam "tank" \
"$CD:18: writeInterval: 1e+300 time steps is more than the limit 9223372036854775807" \
"setEntry $CD writeControl timeStep; setEntry $CD writeInterval 1e300"
mk wcsphFoam-maxDeltaT1e-300 wcsphFoam "tank" \
"$CD:24: maxDeltaT: 1e-300 s gives about 2e+298 time steps to endTime 0.02, more than the limit" \
"echo 'maxDeltaT 1e-300;' >> $CD"
mk wcsphFoam-deltaTFixed1e-300 wcsphFoam "tank" \
"$CD:14: deltaT: a fixed deltaT of 1e-300 s needs about 2e+298 time steps to endTime 0.02, more than the limit" \
"setEntry $CD adjustTimeStep no; setEntry $CD deltaT 1e-300"
mk wcsphFoam-deltaTFixedHuge wcsphFoam "tank" \
"$CD:14: deltaT: a fixed deltaT of 1 s is above the stable step" \
"setEntry $CD adjustTimeStep no; setEntry $CD deltaT 1"
mk wcsphFoam-maxCo1e-300 wcsphFoam "tank" \
"$CD:16: maxCo: must be in 0.01 .. 1, found 1e-300" \
"setEntry $CD maxCo 1e-300"
mk wcsphFoam-writePrecision1e9 wcsphFoam "tank ascii" \
"$CD:21: writePrecision: must be in 1..17, found 1000000000" \
"setEntry $CD writePrecision 1000000000"
mk wcsphFoam-writePrecisionBeyondInt wcsphFoam "tank ascii" \
"$CD:21: writePrecision: integer out of range: '99999999999'" \
"setEntry $CD writePrecision 99999999999"
mk wcsphFoam-purgeWriteBeyondInt wcsphFoam "tank" \
"$CD:19: purgeWrite: integer out of range: '100000000000000000000'" \
"setEntry $CD purgeWrite 100000000000000000000"
mk wcsphFoam-wallCheckIntervalNegative wcsphFoam "tank" \
"$SS:24: wallCheckInterval: must be >= 0 (0: off), found -1" \
"echo 'wallCheckInterval -1;' >> $SS"
mk wcsphFoam-wallCheckIntervalBeyondInt wcsphFoam "tank" \
"$SS:24: wallCheckInterval:" \
"echo 'wallCheckInterval 99999999999;' >> $SS"
mk wcsphFoam-startTimeWordLatestTime wcsphFoam "tank" \
"$CD:11: startTime: expected a number, found 'word'" \
"setEntry $CD startTime word"
mk wcsphFoam-deltaTWordAdjustable wcsphFoam "tank" \
"$CD:14: deltaT: expected a number, found 'abc'" \
"setEntry $CD deltaT abc"
mk wcsphFoam-maxCoWordFixed wcsphFoam "tank" \
"$CD:16: maxCo: expected a number, found 'abc'" \
"setEntry $CD adjustTimeStep no; setEntry $CD maxCo abc"
mk wcsphFoam-cfl1e-300 wcsphFoam "tank" \
"$SS:24: cfl: must be in 0.01 .. 1, found 1e-300" \
"sed -i '/^maxCo/d' $CD; echo 'cfl 1e-300;' >> $SS"
mk wcsphFoam-hByDx1e-300 wcsphFoam "tank" \
"$SS:10: hByDx:" \
"setEntry $SS hByDx 1e-300"
mk wcsphFoam-alpha1e300 wcsphFoam "tank" \
"$SS:13: alpha: 1e+300 is outside the range 0 .. 1" \
"sed -i -E '13s/alpha.*/alpha 1e300;/' $SS"
mk wcsphFoam-delta1e300 wcsphFoam "tank" \
"$SS:18: delta: must be between 0 and 1, found 1e+300" \
"sed -i -E '18s/delta .*/delta 1e300;/' $SS"
mk wcsphFoam-densityBand1e300 wcsphFoam "tank" \
"$SS:24: densityBand: 1e+300 is outside the range 0 .. 1" \
"echo 'densityBand 1e300;' >> $SS"
mk wcsphFoam-rho01e300 wcsphFoam "tank" \
"$PP:9: rho0: 1e+300 kg/m3 is outside the range 1 .. 1e+05 kg/m3" \
"setEntry $PP rho0 1e300"
mk wcsphFoam-gHuge wcsphFoam "tank" \
"$PP:10: g: |g| = 1e+300 m/s2 is outside the range 0.01 .. 1000 m/s2" \
"setEntry $PP g '(0 -1e300)'"
mk wcsphFoam-nu1e300 wcsphFoam "tank" \
"$PP:11: nu: 1e+300 m2/s is outside the range 0 .. 1 m2/s" \
"setEntry $PP nu 1e300"
mk wcsphFoam-c01e300 wcsphFoam "tank" \
"$PRP:24: c0: 1e+300 m/s is outside the range" \
"setEntry $PRP c0 1e300"
mk wcsphFoam-c01e-300 wcsphFoam "tank" \
"$PRP:24: c0: 1e-300 m/s is outside the range" \
"setEntry $PRP c0 1e-300"
mk wcsphFoam-particlePropertiesDxTiny wcsphFoam "tank" \
"$PRP:22: dx: 1e-300 gives a cell grid of about 4.6e+18 cells for the domain box, more than the limit" \
"setEntry $PRP dx 1e-300"

mk wcsphFoam-domainMax1e300 wcsphFoam "tank" \
"$PRP:35: max: the domain box (-0.045, -0.045) - (0.145, 1e+300) at dx = 0.01 gives about" \
"sed -i -E 's/^( *max +).*/\\1(0.145 1e300);/' $PRP"
mk wcsphFoam-channelHeight1e300 wcsphFoam "channel" \
"$PRP:34: max: the domain box (-0.034, -0.018) - (0.234, 1e+300) at dx = 0.004 gives about" \
"sed -i -E 's/^( *max +).*/\\1(0.234 1e300);/' $PRP"
mk wcsphFoam-gZeroAfterGenerate wcsphFoam "tank" \
"$PP:10: g: gravity must point down the y axis" \
"setEntry $PP g '(0 0)'"
mk wcsphFoam-particlePropertiesFifo wcsphFoam "tank" \
"$PRP: not a regular file (a named pipe)" \
"rm $PRP; mkfifo $PRP"
mk wcsphFoam-latestTimeGarbageFolder "wcsphFoam -latestTime" "tank run" \
"1e300/uniform/time: value 0.02 does not match the folder name 1e300" \
"cp -r 0.02 1e300"

# ===================== wcsphFoam: arguments =====================
mk wcsphFoam-threads1e9 "wcsphFoam -threads 1000000000" "tank" \
"-threads: 1000000000 is more than the limit" ""
mk wcsphFoam-threads3x "wcsphFoam -threads 3x" "tank" \
"-threads: expected a positive integer, found '3x'" ""
mk wcsphFoam-threadsNegative "wcsphFoam -threads -4" "tank" \
"-threads: expected a positive integer, found '-4'" ""
mk wcsphFoam-threadsBeyondInt "wcsphFoam -threads 99999999999" "tank" \
"-threads: expected a positive integer, found '99999999999'" ""
mk wcsphFoam-caseMissing "wcsphFoam -case /nonexistent/case" "tank" \
"/nonexistent/case" ""
mk wcsphFoam-readOnlyCase wcsphFoam "tank" \
"cannot create directory: Permission denied" ""
touch "$C/wcsphFoam-readOnlyCase/readonly"

# ===================== wcsphFoam: 3. field files that never end =====================
mk wcsphFoam-fieldFifo wcsphFoam "tank" \
"0/particles/rho: not a regular file (a named pipe)" \
"rm 0/particles/rho; mkfifo 0/particles/rho"
mk wcsphFoam-fieldDevZero wcsphFoam "tank" \
"0/particles/rho: not a regular file (a character device)" \
"rm 0/particles/rho; ln -s /dev/zero 0/particles/rho"
mk wcsphFoam-fieldDevUrandom wcsphFoam "tank" \
"0/particles/rho: not a regular file (a character device)" \
"rm 0/particles/rho; ln -s /dev/urandom 0/particles/rho"
mk wcsphFoam-controlDictFifo wcsphFoam "tank" \
"$CD: not a regular file (a named pipe)" \
"rm $CD; mkfifo $CD"
mk wcsphFoam-uniformTimeFifo wcsphFoam "tank" \
"0/uniform/time: not a regular file (a named pipe)" \
"rm 0/uniform/time; mkfifo 0/uniform/time"
mk wcsphFoam-asciiCount2e32 wcsphFoam "tank ascii" \
"0/particles/rho:206: expected 4294967296 values, found 186" \
"sed -i -E 's/^186\$/4294967296/' 0/particles/rho"
mk wcsphFoam-asciiCountHugeAll wcsphFoam "tank ascii" \
"0/particles/positions:206: expected 1000000000 values, found 186" \
"sed -i -E 's/^186\$/1000000000/' 0/particles/*"
mk wcsphFoam-binaryCountHuge wcsphFoam "tank" \
"0/particles/rho: binary data size mismatch: expected 32000000000 bytes (4000000000 values of 8 bytes), found 1488 bytes (line 19: count 4000000000)" \
"sed -i -E 's/^186\$/4000000000/' 0/particles/rho"
mk wcsphFoam-uniformListHuge wcsphFoam "tank ascii" \
"0/particles/rho:17: count 4294967296" \
"l=\$(grep -n -m1 -E '^186\$' 0/particles/rho | cut -d: -f1); head -n \$((l-1)) 0/particles/rho > x; echo '4294967296{1000}' >> x; echo ';' >> x; mv x 0/particles/rho"
mk wcsphFoam-uniformListHugeAll wcsphFoam "tank ascii" \
"count 2000000000" \
"for f in 0/particles/*; do l=\$(grep -n -m1 -E '^186\$' \$f | cut -d: -f1); head -n \$((l-1)) \$f > x; v=0; case \$f in */U|*/positions) v='(0 0 0)';; */rho) v=1000;; */mass) v=0.1;; esac; echo \"2000000000{\$v}\" >> x; mv x \$f; done"

# ===================== wcsphFoam: 4. the start state =====================
mk wcsphFoam-massZero wcsphFoam "tank ascii" \
"0/particles/mass:156: particle 136 (id 136, fluid): mass 0 must be positive; the run is not started" \
"i=\$(firstIndexOfKind 0/particles 0); setAsciiValue 0/particles/mass \$i 0"
mk wcsphFoam-massNegative wcsphFoam "tank ascii" \
"0/particles/mass:156: particle 136 (id 136, fluid): mass -0.1 must be positive; the run is not started" \
"i=\$(firstIndexOfKind 0/particles 0); setAsciiValue 0/particles/mass \$i -0.1"
mk wcsphFoam-rhoZero wcsphFoam "tank ascii" \
"0/particles/rho:156: particle 136 (id 136, fluid): density 0 is outside rho0 (1 +/- 0.2) = 800 .. 1200; the run is not started" \
"i=\$(firstIndexOfKind 0/particles 0); setAsciiValue 0/particles/rho \$i 0"
mk wcsphFoam-rhoNegative wcsphFoam "tank ascii" \
"0/particles/rho:156: particle 136 (id 136, fluid): density -1000 is outside rho0 (1 +/- 0.2) = 800 .. 1200; the run is not started" \
"i=\$(firstIndexOfKind 0/particles 0); setAsciiValue 0/particles/rho \$i -1000"
mk wcsphFoam-rhoWallZero wcsphFoam "tank ascii" \
"0/particles/rho:20: particle 0 (id 0, wall): density 0 must be positive; the run is not started" \
"setAsciiValue 0/particles/rho 0 0"
mk wcsphFoam-velocity1e300 wcsphFoam "tank ascii" \
"0/particles/U:156: particle 136 (id 136, fluid): speed 1e+300 m/s is above c0 = 7.00357 m/s (constant/particleProperties); the run is not started" \
"i=\$(firstIndexOfKind 0/particles 0); setAsciiValue 0/particles/U \$i '(1e300 0 0)'"
mk wcsphFoam-velocityAbsurd wcsphFoam "tank ascii" \
"0/particles/U:156: particle 136 (id 136, fluid): speed 1000 m/s is above c0 = 7.00357 m/s (constant/particleProperties); the run is not started" \
"i=\$(firstIndexOfKind 0/particles 0); setAsciiValue 0/particles/U \$i '(1000 0 0)'"
mk wcsphFoam-zComponentPosition wcsphFoam "tank ascii" \
"0/particles/positions:156: particle 136 (id 136, fluid): z component 0.5 is not 0 (the solver is 2D)" \
"i=\$(firstIndexOfKind 0/particles 0); line=\$(asciiValueLine 0/particles/positions \$i); sed -i -E \"\${line}s/ 0\\)\$/ 0.5)/\" 0/particles/positions"
mk wcsphFoam-zComponentVelocity wcsphFoam "tank ascii" \
"0/particles/U:156: particle 136 (id 136, fluid): z component 1 is not 0 (the solver is 2D)" \
"i=\$(firstIndexOfKind 0/particles 0); setAsciiValue 0/particles/U \$i '(0 0 1)'"
mk wcsphFoam-kindNegative wcsphFoam "tank ascii" \
"0/particles/kind:" \
"setAsciiValue 0/particles/kind 3 -1"
mk wcsphFoam-idNegative wcsphFoam "tank ascii" \
"0/particles/id:23: value 3 is -5: an id must be >= 0" \
"setAsciiValue 0/particles/id 3 -5"
mk wcsphFoam-idBeyondInt wcsphFoam "tank ascii" "ran correctly" \
"setAsciiValue 0/particles/id 3 99999999999" 0
mk wcsphFoam-mirrorOutOfRange wcsphFoam "tank ascii" \
"0/particles/mirror:20: particle 0 (id 0, wall): mirror point (1e+300, 1e+300) is outside the domain box" \
"setAsciiValue 0/particles/mirror 0 '(1e300 1e300 0)'"
mk wcsphFoam-denormalRho wcsphFoam "tank ascii" \
"0/particles/rho:156: particle 136 (id 136, fluid): density 4.94066e-324 is outside rho0 (1 +/- 0.2) = 800 .. 1200; the run is not started" \
"i=\$(firstIndexOfKind 0/particles 0); setAsciiValue 0/particles/rho \$i 4.9e-324"

# ===================== wcsphFoam: 5. stale results =====================
mk wcsphFoam-timeNameMismatch wcsphFoam "tank run" \
"0.02/uniform/time: value 0.02 does not match the folder name 0.5" \
"setEntry $CD endTime 0.6; mv 0.02 0.5"
mk wcsphFoam-twoSolvers wcsphFoam "tank" "ran correctly" \
"setEntry $CD endTime 20; setEntry $CD writeInterval 5" 0
cat > "$C/wcsphFoam-twoSolvers/during" <<'EOF'
sleep 0.5
"$WCSPHFOAM" > ../second.out 2>&1
echo "second exit $?" >> ../second.out
EOF
cat > "$C/wcsphFoam-twoSolvers/check" <<'EOF'
# the second solver must have refused, naming the lock
grep -q 'second exit 1' ../second.out || { echo "second wcsphFoam did not refuse: $(tail -3 ../second.out)"; exit 1; }
grep -qi 'lock\|already running' ../second.out || { echo "no lock message: $(tail -3 ../second.out)"; exit 1; }
EOF
mk wcsphFoam-runTimeModifiableEndTime wcsphFoam "tank" "ran correctly" \
"setEntry $CD endTime 40; setEntry $CD writeInterval 1; echo 'runTimeModifiable yes;' >> $CD" 0
cat > "$C/wcsphFoam-runTimeModifiableEndTime/during" <<'EOF'
sleep 1
sed -i -E 's/^endTime .*/endTime 8;/' system/controlDict
EOF
cat > "$C/wcsphFoam-runTimeModifiableEndTime/check" <<'EOF'
# the edit endTime 40 -> 8 (after 1 s, at t of about 1-4 s) must be picked up: last folder 8
last=$(ls -d [0-9]* | sort -g | tail -1)
[ "$last" = 8 ] || { echo "runTimeModifiable: endTime edit ignored (last time folder $last, not 8)"; exit 1; }
EOF
mk wcsphFoam-runTimeModifiableBadEdit wcsphFoam "tank" "ran correctly" \
"setEntry $CD endTime 20; setEntry $CD writeInterval 5; echo 'runTimeModifiable yes;' >> $CD" 0
cat > "$C/wcsphFoam-runTimeModifiableBadEdit/during" <<'EOF'
sleep 1
sed -i -E 's/^writeInterval .*/writeInterval -5;/' system/controlDict
EOF
cat > "$C/wcsphFoam-runTimeModifiableBadEdit/check" <<'EOF'
# an invalid edit: the run goes on with the old value and ends at endTime 20
[ -d 20 ] || { echo "no time folder 20"; exit 1; }
EOF

# ===================== wcsphFoam: 6/7 includes and words =====================
mk wcsphFoam-includeDotDotPhysical wcsphFoam "tank" \
"$PP:12: #include \"../../outside/secret\": outside the case" \
"echo '#include \"../../outside/secret\"' >> $PP"
mk wcsphFoam-includeEnvVar wcsphFoam "tank" \
"$CD:24: #include \"\$HOSTILE_SECRET\": environment variables are not expanded in include paths" \
"echo '#include \"\$HOSTILE_SECRET\"' >> $CD"
mk wcsphFoam-bomControlDict wcsphFoam "tank" \
"$CD:1: byte-order mark (U+FEFF) at the start of the file" \
"printf '\\xef\\xbb\\xbf' | cat - $CD > x && mv x $CD"
mk wcsphFoam-nbspField wcsphFoam "tank ascii" \
"0/particles/rho:20: value 0: U+00A0 no-break space before '1011'" \
"line=\$(asciiValueLine 0/particles/rho 0); sed -i -E \"\${line}s/^/\\xc2\\xa0/\" 0/particles/rho"
mk wcsphFoam-bomField wcsphFoam "tank ascii" \
"0/particles/rho:1: byte-order mark (U+FEFF) at the start of the file" \
"printf '\\xef\\xbb\\xbf' | cat - 0/particles/rho > x && mv x 0/particles/rho"
mk wcsphFoam-binaryBytesAsciiField wcsphFoam "tank ascii" \
"0/particles/rho:20: value 0: control character 0x01 (not a text file?)" \
"line=\$(asciiValueLine 0/particles/rho 0); sed -i -E \"\${line}s/^.*/\\x01\\x02\\xff\\xfe/\" 0/particles/rho"
mk wcsphFoam-crlfControlDict wcsphFoam "tank" "ran correctly" \
"sed -i 's/\$/\\r/' $CD $SS $PP" 0
mk wcsphFoam-crlfAsciiField wcsphFoam "tank ascii" "ran correctly" \
"sed -i 's/\$/\\r/' 0/particles/*" 0

# ===================== jumpSample =====================
JSD="FoamFile\\n{\\n    format ascii;\\n    class dictionary;\\n    object jumpSampleDict;\\n}\\nreport tank;\\nsections (0.05);\\naveraging { lastTime yes; }\\nprofile\\n{\\n    spacing %s;\\n}\\n"
mk jumpSample-spacing1e-300 jumpSample "tank run" \
"system/jumpSampleDict:12: spacing: 1e-300 gives about 1e+299 probes, more than the limit" \
"printf '$JSD' 1e-300 > system/jumpSampleDict"
mk jumpSample-spacing1e-9 jumpSample "tank run" \
"system/jumpSampleDict:12: spacing: 1e-09 gives about 1e+08 probes, more than the limit" \
"printf '$JSD' 1e-9 > system/jumpSampleDict"
mk jumpSample-spacingNegative jumpSample "tank run" \
"system/jumpSampleDict:12: spacing: must be positive, found -0.01" \
"printf '$JSD' -0.01 > system/jumpSampleDict"
mk jumpSample-spacing1e300 jumpSample "tank run" \
"system/jumpSampleDict:12: spacing:" \
"printf '$JSD' 1e300 > system/jumpSampleDict"
mk jumpSample-sectionsHuge jumpSample "tank run" \
"system/jumpSampleDict:8: sections:" \
"printf '$JSD' 0.0025 > system/jumpSampleDict; sed -i -E 's/^sections.*/sections (1e300 -1e300 nan);/' system/jumpSampleDict"
mk jumpSample-plotsProfilesHuge "jumpSample -noPlots" "tank run" \
"system/jumpSampleDict:16: profiles: integer out of range: '99999999999'" \
"printf '$JSD' 0.0025 > system/jumpSampleDict; printf 'plots\\n{\\n    profiles 99999999999;\\n}\\n' >> system/jumpSampleDict"
mk jumpSample-lastFractionHuge jumpSample "tank run" \
"system/jumpSampleDict:9: lastFraction: must be in (0, 1], found 1e+300" \
"printf '$JSD' 0.0025 > system/jumpSampleDict; sed -i -E 's/lastTime yes/lastFraction 1e300/' system/jumpSampleDict"
mk jumpSample-timeReversed "jumpSample -time 1:0" "tank run" \
"-time: reversed range '1:0' (1 > 0)" ""
mk jumpSample-timeGarbage "jumpSample -time \$%^" "tank run" \
"-time: invalid time range" ""
mk jumpSample-timeNaN "jumpSample -time nan" "tank run" \
"-time: invalid time" ""
mk jumpSample-timeNameMismatch jumpSample "tank run" \
"0.02/uniform/time: value 0.02 does not match the folder name 0.5" \
"mv 0.02 0.5"
mk jumpSample-dictFifo jumpSample "tank run" \
"system/jumpSampleDict: not a regular file (a named pipe)" \
"mkfifo system/jumpSampleDict"
mk jumpSample-fieldDevZero jumpSample "tank run" \
"0.02/particles/rho: not a regular file (a character device)" \
"rm 0.02/particles/rho; ln -s /dev/zero 0.02/particles/rho"
mk jumpSample-includeDotDot jumpSample "tank run" \
"system/jumpSampleDict:7: #include \"../../outside/secret\": outside the case" \
"printf 'FoamFile\\n{\\n    format ascii;\\n    class dictionary;\\n    object jumpSampleDict;\\n}\\n#include \"../../outside/secret\"\\n' > system/jumpSampleDict"

# ===================== particlesToVTK =====================
mk particlesToVTK-timeReversed "particlesToVTK -time 1:0" "tank run" \
"-time: reversed range '1:0' (1 > 0)" ""
mk particlesToVTK-fieldFifo particlesToVTK "tank run" \
"0.02/particles/rho: not a regular file (a named pipe)" \
"rm 0.02/particles/rho; mkfifo 0.02/particles/rho"
mk particlesToVTK-readOnlyCase particlesToVTK "tank run" \
"cannot write VTK/: Permission denied (the case folder is read-only)" ""
touch "$C/particlesToVTK-readOnlyCase/readonly"
mk particlesToVTK-vtkIsFile particlesToVTK "tank run" \
"VTK: exists and is not a directory" \
"echo x > VTK"
mk particlesToVTK-binaryCountHuge particlesToVTK "tank run" \
"0.02/particles/rho: binary data size mismatch: expected 32000000000 bytes (4000000000 values of 8 bytes), found 1488 bytes (line 19: count 4000000000)" \
"sed -i -E 's/^186\$/4000000000/' 0.02/particles/rho"
echo "$(ls "$C" | wc -l) cases written"
