#!/usr/bin/env bash
# bench_look.sh end to end on the constructed materials (make_look_fixtures' look_grid.3ds as a
# one-file corpus): 3ds2gltf and Assimp conversions, three.js renders in headless Chromium, then
# phong3ds bench look. Checks: every material is measured for (a) and (c) with none unmatched;
# three.js (fitted) agrees with the tracer's glTF BRDF within docs/GLTF.md §10's tolerance for
# the constructed grid's fitted factors (max mean ≤ 4.5, max p95 ≤ 6.5: their high F0 meets
# three.js' multiple-scattering compensation), and the (a) row's median stays within 1 of the
# tracer row's.
#   run_bench_look_test.sh MAKE_LOOK_FIXTURES BUILD OUTDIR
# Exit 0 pass, 1 fail, 77 skipped (no node, chromium, puppeteer-core or assimp).
set -euo pipefail
fixtures="$1"; build="$2"; out="$3"
if ! command -v "${ASSIMP:-assimp}" >/dev/null; then
  echo "run_bench_look_test: SKIP — no assimp on PATH (Debian assimp-utils)"
  exit 77
fi
rm -rf "$out"
mkdir -p "$out/corpus/grid"
"$fixtures" "$out/corpus/grid"
rm "$out/corpus/grid/look_grid.mli"
set +e
bash "$(dirname "${BASH_SOURCE[0]}")/bench_look.sh" "$build" "$out/run" "$out/corpus" > "$out/log.txt" 2>&1
rc=$?
set -e
cat "$out/log.txt"
[ $rc -eq 77 ] && exit 77
if [ $rc -ne 0 ]; then echo "FAIL bench_look.sh exit $rc"; exit 1; fi
md="$out/run/bench/look.md"
fail=0
grep -q '^| (a) three.js: 3ds2gltf (fitted) | 40 | 0 |' "$md" || { echo "FAIL (a): not 40 materials, 0 unmatched"; fail=1; }
grep -q '^| (c) three.js: assimp export -f gltf2 | 40 | 0 |' "$md" || { echo "FAIL (c): not 40 materials, 0 unmatched"; fail=1; }
# The agreement table's row: | materials | median mean | max mean | median p95 | max p95 |
agree=$(awk '/^### look: agreement/ {a = 1; next} a && /^\| [0-9]/ {print; exit}' "$md")
echo "agreement: $agree"
echo "$agree" | awk -F'|' '{ if (!($2 == 40 && $4 <= 4.5 && $6 <= 6.5)) exit 1 }' ||
  { echo "FAIL agreement beyond mean 4.5 / p95 6.5: $agree"; fail=1; }
a=$(awk -F'|' '$2 ~ /^ \(a\)/ {print $5}' "$md"); t=$(awk -F'|' '$2 ~ /^ tracer/ {print $5}' "$md")
awk -v a="$a" -v t="$t" 'BEGIN { d = a - t; if (d < 0) d = -d; exit d <= 1.0 ? 0 : 1 }' ||
  { echo "FAIL (a) median $a vs tracer $t"; fail=1; }
[ $fail -eq 0 ] && echo "run_bench_look_test: ok"
exit $fail
