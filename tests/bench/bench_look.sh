#!/usr/bin/env bash
# `phong3ds bench look` end to end (docs/GLTF.md §10): every .3ds of CORPUS converted to glTF
# three ways, each material rendered by three.js (tests/js/look_render.mjs, headless Chromium),
# then measured against the Phong swatch by `phong3ds bench look`.
#
#   tests/bench/bench_look.sh BUILD OUTDIR [CORPUS]     (CORPUS default ../shared/corpus)
#
# Steps, all under OUTDIR:
#   stage/      each .3ds copied alone (no texture beside it: the conversions are colour-only, as
#               the Phong side, so a found texture does not turn a base colour factor white)
#   gltf/fitted/     3ds2gltf stage -o … (tree mode, default factors)
#   gltf/formulas/   3ds2gltf stage -o … --pbr formulas (left out, with a line saying so, by a
#                    3ds2gltf without --pbr)
#   gltf/assimp/     assimp export FILE OUT.gltf -f gltf2, per file (Debian assimp-utils)
#   renders/<variant>/<path>/look.json + PNGs   (a failed conversion: look.json with its error)
#   bench/      phong3ds bench look's tables (look.md, look.tsv, look_materials.tsv, summary.md)
# Exit: phong3ds bench's exit code; 77 when node, chromium or the npm packages are missing.
set -euo pipefail
if [ $# -lt 2 ]; then
  echo "usage: bench_look.sh BUILD OUTDIR [CORPUS]" >&2
  exit 1
fi
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="$(cd "$1" && pwd)"
out="$2"
corpus="${3:-$here/../shared/corpus}"
phong3ds="$build/src/cli/phong3ds"
conv="$build/converters/3ds2gltf/3ds2gltf"
assimp="${ASSIMP:-assimp}"
if ! command -v node >/dev/null; then
  echo "bench_look: SKIP — node is not installed (scripts/setup.sh)"
  exit 77
fi
[ -d "$corpus" ] || { echo "bench_look: no corpus folder $corpus" >&2; exit 2; }
mkdir -p "$out"
out="$(cd "$out" && pwd)"
corpus="$(cd "$corpus" && pwd)"
rm -rf "$out/stage" "$out/gltf" "$out/renders"
mkdir -p "$out/stage" "$out/gltf" "$out/renders"
t0=$(date +%s.%N)

# Stage: the .3ds files alone, in the corpus' layout.
(cd "$corpus" && find . -type f -iname '*.3ds' -print0 | sort -z) > "$out/files.z"
while IFS= read -r -d '' f; do
  mkdir -p "$out/stage/$(dirname "$f")"
  cp "$corpus/$f" "$out/stage/$f"
done < "$out/files.z"

# Conversions. Tree mode names OUT/<path>.gltf (the extension replaced).
variants=(fitted)
"$conv" "$out/stage" -o "$out/gltf/fitted" -j 2 -q || true
if "$conv" --help 2>&1 | grep -q -- '--pbr'; then
  "$conv" "$out/stage" -o "$out/gltf/formulas" -j 2 -q --pbr formulas || true
  variants+=(formulas)
else
  echo "bench_look: $conv has no --pbr: variant (b) formulas left out"
fi
if command -v "$assimp" >/dev/null; then
  variants+=(assimp)
  while IFS= read -r -d '' f; do
    g="$out/gltf/assimp/${f%.*}.gltf"
    mkdir -p "$(dirname "$g")"
    "$assimp" export "$out/stage/$f" "$g" -f gltf2 >"$g.log" 2>&1 || rm -f "$g"
  done < "$out/files.z"
else
  echo "bench_look: no $assimp on PATH: variant (c) assimp left out"
fi
t_conv=$(date +%s.%N)

# Renders: one Chromium for every file of every variant.
: > "$out/jobs.tsv"
for v in "${variants[@]}"; do
  while IFS= read -r -d '' f; do
    f="${f#./}"
    g="$out/gltf/$v/${f%.*}.gltf"
    r="$out/renders/$v/$f"
    if [ -f "$g" ]; then
      printf '%s\t%s\n' "$g" "$r" >> "$out/jobs.tsv"
    else
      mkdir -p "$r"
      printf '{"source": null, "materials": [], "error": "%s: conversion failed"}\n' "$v" > "$r/look.json"
    fi
  done < "$out/files.z"
done
set +e
node "$here/tests/js/look_render.mjs" --jobs "$out/jobs.tsv"
rc=$?
set -e
if [ $rc -eq 77 ]; then exit 77; fi
t_render=$(date +%s.%N)

"$phong3ds" bench look --renders "$out/renders" --corpus "$corpus" -o "$out/bench" -q
rc=$?
t_end=$(date +%s.%N)
cat "$out/bench/look.md"
awk -v a="$t0" -v b="$t_conv" -v c="$t_render" -v d="$t_end" -v v="${variants[*]}" 'BEGIN {
  printf "bench_look: variants %s; convert %.1f s, three.js renders %.1f s, bench look %.1f s, total %.1f s\n",
         v, b - a, c - b, d - c, d - a }'
exit $rc
