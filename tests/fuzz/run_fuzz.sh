#!/usr/bin/env bash
# Builds the libFuzzer targets with clang and runs each for SECONDS_PER_TARGET seconds, one at a
# time on one core, seeded from the writer3ds fixtures, the committed crash regressions, the
# bundled samples and, when present, ../shared/corpus (next to the repository).
#
# usage: tests/fuzz/run_fuzz.sh SECONDS_PER_TARGET [BUILD_DIR]
#   BUILD_DIR defaults to <repo>/build-fuzz. Work files (new corpus units, crash artifacts,
#   logs) go to BUILD_DIR/fuzz-work/<target>/. Set P3DS_FUZZ_TARGETS="fuzz_reader fuzz_dump"
#   to run only some targets, P3DS_FUZZ_TIMEOUT=S to call an input that runs longer than S seconds
#   a hang (10 by default; more for long runs on a machine shared with other work).
# Exit status: 0 when every target ran its time without a crash, leak, timeout (see above, for
# one input), out-of-memory (> 2 GiB) or broken invariant; 1 otherwise (the artifact's path
# is printed). For each target it prints executions, exec/s, coverage (cov: edges, ft:
# features) and the corpus size at the end.
set -euo pipefail
secs="${1:?usage: run_fuzz.sh SECONDS_PER_TARGET [BUILD_DIR]}"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="${2:-$here/build-fuzz}"
fuzzdir="$here/tests/fuzz"
corpus="$here/../shared/corpus"

gen=(); command -v ninja >/dev/null && gen=(-G Ninja)
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
# Asserts on (P3DS_ASSERTS: RelWithDebInfo without NDEBUG) and warnings as errors, as in CI's
# other builds.
mkdir -p "$build"
cmake -S "$here" -B "$build" "${gen[@]}" "${launcher[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DP3DS_ASSERTS=ON -DP3DS_WERROR=ON \
  -DP3DS_FUZZ=ON -DP3DS_TESTS=ON -DP3DS_BENCH=OFF >"$build/configure.log" 2>&1 || {
  cat "$build/configure.log"; exit 1; }
cmake --build "$build" --target fuzz_all -j"$(nproc)"

list="$build/tests/fuzz/fuzz_targets.txt"
[ -f "$list" ] || { echo "run_fuzz.sh: $list missing (no fuzz targets configured)"; exit 1; }
work="$build/fuzz-work"
mkdir -p "$work"

# Seed folders, made afresh each run.
seeds3ds="$work/seeds-3ds"; seedsjson="$work/seeds-json"
rm -rf "$seeds3ds" "$seedsjson"; mkdir -p "$seeds3ds" "$seedsjson"
"$build/tests/fuzz/make_fuzz_seeds" "$seeds3ds" >/dev/null
find "$fuzzdir/regressions" -maxdepth 1 -type f -name '*.3ds' -exec cp {} "$seeds3ds/" \; 2>/dev/null || true
find "$fuzzdir/regressions" -maxdepth 1 -type f -name '*.json' -exec cp {} "$seedsjson/" \; 2>/dev/null || true
n=0
if [ -d "$corpus" ]; then
  while IFS= read -r -d '' f; do
    n=$((n + 1)); cp "$f" "$seeds3ds/corpus_${n}_$(basename "$f")"
  done < <(find "$corpus" -type f \( -iname '*.3ds' -o -iname '*.mli' -o -name testFormatDetection \) -not -path '*/peers/*' -print0 | sort -z)
  echo "seeds: $n corpus files from ../shared/corpus"
else
  echo "seeds: ../shared/corpus absent; fixtures only"
fi
n=0
while IFS= read -r -d '' f; do
  n=$((n + 1)); cp "$f" "$seedsjson/sample_${n}_$(basename "$f")"
done < <(find "$here/samples" "$here/tests" -type f -name '*.json' -not -path '*/node_modules/*' \
           -not -name 'package*.json' -print0 2>/dev/null | sort -z)
[ "$n" -gt 0 ] || printf '{"objects":[{"type":"sphere","center":[0,0,0],"radius":1}]}' >"$seedsjson/minimal.json"

status=0
summary=()
while read -r target dict kind; do
  [ -n "$target" ] || continue
  if [ -n "${P3DS_FUZZ_TARGETS:-}" ] && [[ " $P3DS_FUZZ_TARGETS " != *" $target "* ]]; then continue; fi
  exe="$build/tests/fuzz/$target"
  t="$work/$target"; mkdir -p "$t/corpus" "$t/artifacts"
  seeds="$seeds3ds"; [ "$kind" = json ] && seeds="$seedsjson"
  log="$t/fuzz.log"
  echo "== $target: ${secs}s"
  rc=0
  ASAN_OPTIONS="detect_leaks=1:allocator_may_return_null=1:${ASAN_OPTIONS:-}" \
  UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:${UBSAN_OPTIONS:-}" \
    "$exe" "$t/corpus" "$seeds" -dict="$fuzzdir/$dict" -max_total_time="$secs" -timeout="${P3DS_FUZZ_TIMEOUT:-10}" \
      -rss_limit_mb=2048 -max_len=65536 -print_final_stats=1 -workers=1 \
      -artifact_prefix="$t/artifacts/" >"$log" 2>&1 || rc=$?
  last="$(grep -E '^#[0-9]+' "$log" | tail -1 || true)"
  execs="$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)"
  rate="$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)"
  cov="$(echo "$last" | sed -n 's/.*cov: \([0-9]*\).*/\1/p')"
  ft="$(echo "$last" | sed -n 's/.*ft: \([0-9]*\).*/\1/p')"
  units="$(find "$t/corpus" -type f | wc -l)"
  line="$target: ${execs:-?} execs (${rate:-?}/s), cov ${cov:-?}, ft ${ft:-?}, corpus $units new units"
  if [ "$rc" -ne 0 ]; then
    status=1
    line="$line — FAILED (exit $rc)"
    echo "$line"; grep -E 'ERROR|SUMMARY|invariant violated|Assertion|terminate called|what\(\)|runtime error|Test unit written| in p3ds::' "$log" | head -24 || true
    ls "$t/artifacts" 2>/dev/null | sed "s|^|  artifact: $t/artifacts/|"
  else
    echo "$line"
  fi
  summary+=("$line")
done <"$list"

echo "== fuzz summary (${secs}s per target)"
printf '%s\n' "${summary[@]}"
exit "$status"
