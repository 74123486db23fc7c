#!/usr/bin/env bash
# The whole test suite, as CI runs it:
#   1. Release build, every test (unit, corpus differential, stress, glTF validator, three.js,
#      figures, browser, mutation), and the install step;
#   2. the same suite built with AddressSanitizer + UBSan;
#   3. a short run of every libFuzzer target.
# Set P3DS_FUZZ_SECONDS (default 20 per target) to fuzz longer; P3DS_SKIP_SANITIZE=1 or
# P3DS_SKIP_FUZZ=1 to leave a stage out while developing.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"
jobs="$(nproc)"
bash scripts/setup.sh

echo "== [1/3] release build and tests"
bash scripts/build.sh "$here/build"
ctest --test-dir "$here/build" --output-on-failure -j"$jobs" --timeout 600
prefix="$(mktemp -d)"
cmake --install "$here/build" --prefix "$prefix" >/dev/null
"$prefix/bin/phong3ds" --version && "$prefix/bin/3ds2gltf" --version
rm -rf "$prefix"

if [ "${P3DS_SKIP_SANITIZE:-0}" != 1 ]; then
  echo "== [2/3] AddressSanitizer + UBSan build and tests"
  bash scripts/build.sh "$here/build-asan" -DP3DS_SANITIZE=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo -DP3DS_BENCH=OFF
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    ctest --test-dir "$here/build-asan" --output-on-failure -j"$jobs" --timeout 900 -LE no_sanitize
fi

if [ "${P3DS_SKIP_FUZZ:-0}" != 1 ]; then
  echo "== [3/3] libFuzzer smoke runs"
  bash tests/fuzz/run_fuzz.sh "${P3DS_FUZZ_SECONDS:-20}" "$here/build-fuzz"
fi
echo "== all test stages passed"
