#!/bin/sh
# check_outputs.sh 3DS2GLTF MAKE_FIXTURES CORPUS JSDIR WORKDIR [MAKE_TEXTURE_FIXTURES]
# Converts the fixtures, the texture asset tree (tests/gltf/texture_fixtures.h: images converted
# from BMP, TGA, TIFF, GIF) and every corpus file (.gltf and .glb; --pbr formulas, whose base
# colours three.js is checked against), and the fixtures and corpus again with the default
# --pbr fitted (.gltf, under fitted/: base colours checked up to one scale per material), then
# runs the Khronos validator (0 errors and 0 warnings required) and three.js's GLTFLoader
# (material count and base colours) on every output. Exit 77 (CTest "skipped") when node or tests/js/node_modules is missing.
set -u
EXE=$1 MKFIX=$2 CORPUS=$3 JS=$4 WORK=$5 MKTEX=${6:-}
if ! command -v node >/dev/null 2>&1 || [ ! -d "$JS/node_modules/gltf-validator" ] || [ ! -d "$JS/node_modules/three" ]; then
  echo "SKIPPED: node or $JS/node_modules (gltf-validator, three) missing; run scripts/setup.sh"
  exit 77
fi
rm -rf "$WORK" && mkdir -p "$WORK/fixtures" "$WORK/out" "$WORK/fitted" || exit 1
"$MKFIX" "$WORK/fixtures" || exit 1
fail=0
"$EXE" -q --pbr formulas "$WORK/fixtures" -o "$WORK/out/fixtures" || { echo "FAIL: fixture conversion"; fail=1; }
"$EXE" -q --pbr formulas --glb "$WORK/fixtures" -o "$WORK/out/fixtures_glb" || { echo "FAIL: fixture conversion (glb)"; fail=1; }
"$EXE" -q "$WORK/fixtures" -o "$WORK/fitted/fixtures" || { echo "FAIL: fixture conversion (fitted)"; fail=1; }
if [ -n "$MKTEX" ]; then
  "$MKTEX" "$WORK/texfix" || exit 1
  "$EXE" -q --pbr formulas "$WORK/texfix" -o "$WORK/out/texfix" || { echo "FAIL: texture fixture conversion"; fail=1; }
  "$EXE" -q --pbr formulas --glb "$WORK/texfix" -o "$WORK/out/texfix_glb" || { echo "FAIL: texture fixture conversion (glb)"; fail=1; }
  "$EXE" -q "$WORK/texfix" -o "$WORK/fitted/texfix" || { echo "FAIL: texture fixture conversion (fitted)"; fail=1; }
  n_png=$(find "$WORK/out/texfix" -name '*.png' | wc -l)
  [ "$n_png" -eq 7 ] || { echo "FAIL: $n_png images written beside the texture fixture's .gltf, 7 expected"; fail=1; }
fi
if [ -d "$CORPUS" ]; then
  for fmt in gltf glb; do
    flag=""; dest="$WORK/out/corpus"
    [ $fmt = glb ] && { flag="--glb"; dest="$WORK/out/corpus_glb"; }
    "$EXE" -q --pbr formulas $flag "$CORPUS" -o "$dest" 2>"$WORK/corpus_$fmt.err"
    rc=$?
    # Only files that are not 3DS at all may fail (the corpus has a 0-byte and a non-3DS file).
    grep '^failed: ' "$WORK/corpus_$fmt.err" | sed 's/^failed: \([^:]*\):.*/\1/' | while read -r f; do
      magic=$(od -An -tx1 -N2 "$f" | tr -d ' ')
      case "$magic" in 4d4d|aa3d) echo "FAIL: $f is a 3DS file and did not convert"; exit 1;; esac
      echo "expected failure (not a 3DS file): $f"
    done || fail=1
    [ $rc -eq 0 ] || [ $rc -eq 2 ] || { echo "FAIL: corpus conversion exit $rc"; cat "$WORK/corpus_$fmt.err"; fail=1; }
  done
  "$EXE" -q "$CORPUS" -o "$WORK/fitted/corpus" 2>"$WORK/corpus_fitted.err"
  rc=$?
  [ $rc -eq 0 ] || [ $rc -eq 2 ] || { echo "FAIL: corpus conversion (fitted) exit $rc"; cat "$WORK/corpus_fitted.err"; fail=1; }
else
  echo "corpus not found at $CORPUS: only the fixtures are checked"
fi
files=$(find "$WORK/out" -name '*.gltf' -o -name '*.glb' | sort)
fitted=$(find "$WORK/fitted" -name '*.gltf' -o -name '*.glb' | sort)
n=$(echo "$files" "$fitted" | wc -w)
echo "checking $n outputs"
# shellcheck disable=SC2086
node "$JS/validate.mjs" $files $fitted > "$WORK/validate.log" 2>&1 || fail=1
grep -v '^ok ' "$WORK/validate.log"
# shellcheck disable=SC2086
node "$JS/three_load.mjs" --peers "$CORPUS/peers" --outroot "$WORK/out" $files > "$WORK/three.log" 2>&1 || fail=1
grep -v '^ok ' "$WORK/three.log"
# shellcheck disable=SC2086
node "$JS/three_load.mjs" --scaled-base --peers "$CORPUS/peers" --outroot "$WORK/fitted" $fitted > "$WORK/three_fitted.log" 2>&1 || fail=1
grep -v '^ok ' "$WORK/three_fitted.log"
exit $fail
