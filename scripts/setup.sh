#!/usr/bin/env bash
# Installs every Debian package the build, the tests and the benchmarks need, and the
# npm tools the checks use (Khronos glTF-Validator, three.js). Idempotent: skips what is present.
# Run as root on Debian 12.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

pkgs=(
  build-essential cmake pkg-config ninja-build ccache
  clang libclang-rt-14-dev clang-format-14
  libglm-dev libtinygltf-dev nlohmann-json3-dev libembree-dev libopenimageio-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  lib3ds-dev libassimp-dev assimp-utils
  chromium fonts-dejavu-core librsvg2-bin linux-perf
  # The viewer's Firefox test: headless firefox-esr finds WebGL only when its GL probe reaches an
  # X server (Xvfb), and then renders with Mesa's software rasteriser (llvmpipe, libgl1-mesa-dri).
  firefox-esr xvfb libgl1 libgl1-mesa-dri
)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  if [ "$(id -u)" -ne 0 ]; then echo "setup: must run as root to install packages" >&2; exit 1; fi
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "setup: all Debian packages present"
fi

# Node.js with npm: the machine's own (NodeSource) build is used when present; Debian's
# nodejs/npm packages are installed only when node is missing (they conflict with NodeSource's).
if ! command -v node >/dev/null || ! command -v npm >/dev/null; then
  apt-get install -y -qq --no-install-recommends nodejs npm
fi

# npm packages, installed into tests/js/node_modules (not committed): the glTF checks
# (gltf-validator, three), the viewer's three.js (compiled into phong3ds at build time:
# src/viewer/CMakeLists.txt) and puppeteer-core for the viewer's browser tests (it drives
# Debian's chromium and firefox-esr; it downloads no browser).
if [ ! -d "$here/tests/js/node_modules/gltf-validator" ] || [ ! -d "$here/tests/js/node_modules/three" ] ||
   [ ! -d "$here/tests/js/node_modules/puppeteer-core" ]; then
  echo "setup: installing npm packages for tests/js"
  (cd "$here/tests/js" && npm ci --no-audit --no-fund --loglevel=error 2>/dev/null || npm install --no-audit --no-fund --loglevel=error)
else
  echo "setup: npm packages present"
fi
