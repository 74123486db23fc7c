#!/usr/bin/env bash
# The main job on the bundled samples: set up, build, install into out/prefix, then
#   - dump the bundled sample scene's materials,
#   - convert it to glTF (out/sample.gltf) and validate it,
#   - render a swatch of each sample material,
#   - reproduce the paper's figures into out/figures (open out/figures/index.html).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"
bash scripts/setup.sh
bash scripts/build.sh "$here/build"
cmake --install "$here/build" --prefix "$here/out/prefix" >/dev/null
bin="$here/out/prefix/bin"
samples="$here/build/samples"
mkdir -p out

echo "== phong3ds dump $samples/phong_scene.3ds"
"$bin/phong3ds" dump "$samples/phong_scene.3ds"
echo "== 3ds2gltf -> out/sample.gltf"
"$bin/3ds2gltf" "$samples/phong_scene.3ds" -o out/sample.gltf
node tests/js/validate.mjs out/sample.gltf
echo "== phong3ds swatch -> out/swatches/"
mkdir -p out/swatches
"$bin/phong3ds" swatch "$samples/phong_scene.3ds" -o out/swatches/swatch.png
echo "== phong3ds figures -> out/figures/index.html"
"$bin/phong3ds" figures -o out/figures
echo "done: out/sample.gltf, out/swatches/, out/figures/index.html"
