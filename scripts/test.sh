#!/usr/bin/env bash
# The whole test suite, as CI runs it:
#   0. the format check (scripts/check_format.sh: clang-format 14 over every tracked C/C++ file);
#   1. Release build with -Werror, every test (unit, corpus differential, stress, include
#      layering, glTF validator, three.js, figures, browser, mutation), and the install step;
#   2. the same suite built with AddressSanitizer + UBSan and the asserts on (RelWithDebInfo
#      without NDEBUG), -Werror;
#   3. a short run of every libFuzzer target (clang, -Werror, asserts on).
# Every build configures P3DS_REQUIRE_CORPUS=ON: a test that would skip (no ../shared/corpus,
# no tests/js/node_modules, no chromium or rsvg-convert) fails instead, so the suite cannot pass
# without what it checks against. Per-test time limits are hang guards only.
#
# While developing (never under CI=true): P3DS_ALLOW_SKIPS=1 lets such tests skip;
# P3DS_SKIP_FORMAT=1, P3DS_SKIP_SANITIZE=1 or P3DS_SKIP_FUZZ=1 leave a stage out.
# P3DS_FUZZ_SECONDS (default 20 per target) fuzzes longer.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"
jobs="$(nproc)"
if [ "${CI:-}" = true ]; then
  for v in P3DS_ALLOW_SKIPS P3DS_SKIP_FORMAT P3DS_SKIP_SANITIZE P3DS_SKIP_FUZZ; do
    if [ "${!v:-0}" != 0 ]; then echo "test.sh: $v is not allowed under CI=true" >&2; exit 1; fi
  done
fi
require=ON
[ "${P3DS_ALLOW_SKIPS:-0}" = 1 ] && require=OFF
strict=(-DP3DS_WERROR=ON -DP3DS_REQUIRE_CORPUS="$require")
stage_start=$SECONDS
stage_done() { echo "== $1: $((SECONDS - stage_start)) s"; stage_start=$SECONDS; }

bash scripts/setup.sh
stage_done "setup"

if [ "${P3DS_SKIP_FORMAT:-0}" != 1 ]; then
  echo "== [0/3] format check"
  bash scripts/check_format.sh
  stage_done "[0/3] format check"
fi

echo "== [1/3] release build and tests"
bash scripts/build.sh "$here/build" -DCMAKE_BUILD_TYPE=Release -DP3DS_ASSERTS=OFF "${strict[@]}"
ctest --test-dir "$here/build" --output-on-failure -j"$jobs" --timeout 600
prefix="$(mktemp -d)"
cmake --install "$here/build" --prefix "$prefix" >/dev/null
"$prefix/bin/phong3ds" --version && "$prefix/bin/3ds2gltf" --version
rm -rf "$prefix"
stage_done "[1/3] release build and tests"

if [ "${P3DS_SKIP_SANITIZE:-0}" != 1 ]; then
  echo "== [2/3] AddressSanitizer + UBSan build and tests, asserts on"
  bash scripts/build.sh "$here/build-asan" -DP3DS_SANITIZE=ON -DP3DS_ASSERTS=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DP3DS_BENCH=OFF "${strict[@]}"
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    ctest --test-dir "$here/build-asan" --output-on-failure -j"$jobs" --timeout 900 -LE no_sanitize
  stage_done "[2/3] sanitizer build and tests"
fi

if [ "${P3DS_SKIP_FUZZ:-0}" != 1 ]; then
  echo "== [3/3] libFuzzer smoke runs"
  bash tests/fuzz/run_fuzz.sh "${P3DS_FUZZ_SECONDS:-20}" "$here/build-fuzz"
  stage_done "[3/3] fuzz smoke runs"
fi
echo "== all test stages passed"
