#!/usr/bin/env bash
# Rewrites the figure goldens (tests/figures/golden/) from the current code: builds
# figures_make_goldens in BUILD_DIR and runs it, then lists what changed. The tests never write
# a golden; this is the one way to change them, after an intended change to a scene file, the
# shading law or the tracer's sampling. Look at every changed image before committing it, and
# say in the commit what changed and why (tests/figures/golden/README.md).
# usage: scripts/update_goldens.sh [BUILD_DIR]   (default: build)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$here/build}"
[ -f "$build/CMakeCache.txt" ] || { echo "update_goldens: $build is not a configured build tree (scripts/build.sh)" >&2; exit 1; }
cmake --build "$build" --target figures_make_goldens
"$build/tests/figures/figures_make_goldens" "$here/tests/figures/golden"
echo "== changed goldens (review each before committing):"
git -C "$here" status --short -- tests/figures/golden
