#!/bin/bash
# bench_convert.sh [3DS2GLTF] [CORPUS] [RUNS]  — a benchmark, not a test.
# Converts every .3ds file of the corpus with 3ds2gltf and with `assimp export IN OUT -f gltf2`
# (Debian assimp-utils) in the same run, RUNS times each (default 5), alternating the tools, and
# prints the median wall time of each (process start-up included: that is what a user waits
# for) and the median CPU time (perf stat task-clock: steadier on a busy machine), the
# ratios, and each tool's start-up alone (`--version` / `assimp version`).
# Each run writes into a fresh folder (both tools), so 3ds2gltf's rename-into-place (its
# whole-or-nothing output) does not replace an existing file; replacing one makes ext4 flush the
# data first (auto_da_alloc), a few ms per file more. Times include process start-up: the last
# lines give each tool's start-up alone.
# Files neither tool can read (the 0-byte and the non-3DS file) are listed and skipped.
set -u
EXE=${1:-build/converters/3ds2gltf/3ds2gltf}
CORPUS=${2:-../shared/corpus}
RUNS=${3:-5}
command -v assimp >/dev/null || { echo "assimp (assimp-utils) not installed"; exit 1; }
command -v perf >/dev/null || { echo "perf (linux-perf) not installed: needed for CPU times"; exit 1; }
[ -x "$EXE" ] || { echo "3ds2gltf not found at $EXE"; exit 1; }
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT

now() { date +%s%N; }
# median of the arguments (ns) in ms with 2 decimals
median_ms() { printf '%s\n' "$@" | sort -n | awk '{a[NR]=$1} END {m = (NR % 2) ? a[(NR+1)/2] : (a[NR/2] + a[NR/2+1]) / 2; printf "%.2f", m / 1e6}'; }
time_cmd() {  # prints "WALL_MS CPU_MS" (medians of RUNS runs of "$@"); returns 1 if it ever failed
  local t=() c=() s e ok=0
  for ((i = 0; i < RUNS; ++i)); do
    rm -rf "$TMP/out" && mkdir "$TMP/out"  # fresh outputs for both tools (not timed)
    s=$(now); "$@" >/dev/null 2>&1 || ok=1; e=$(now)  # wall: without perf in the way
    t+=($((e - s)))
    rm -rf "$TMP/out" && mkdir "$TMP/out"
    perf stat -x, -e task-clock -o "$TMP/time" "$@" >/dev/null 2>&1 || ok=1
    c+=($(awk -F, '/task-clock/ {printf "%d", $1 * 1e6}' "$TMP/time"))
  done
  echo "$(median_ms "${t[@]}") $(median_ms "${c[@]}")"
  return $ok
}

ours_start=$(time_cmd "$EXE" --version)
assimp_start=$(time_cmd assimp version)
true_start=$(time_cmd /bin/true)
printf '%-58s %8s %6s | %9s %9s %6s | %8s %8s %6s\n' file bytes tris "ours_wall" "asmp_wall" ratio "ours_cpu" "asmp_cpu" ratio
worst=""
while IFS= read -r -d '' f; do
  rel=${f#"$CORPUS"/}
  size=$(stat -c %s "$f")
  if ! "$EXE" -q "$f" -o "$TMP/probe.gltf" 2>/dev/null; then
    echo "skipped (not a 3DS file): $rel"; continue
  fi
  faces=$("$EXE" -v "$f" -o "$TMP/probe.gltf" 2>&1 | sed -n 's/.* \([0-9]*\) triangles.*/\1/p' | tail -1)
  a=$(time_cmd assimp export "$f" "$TMP/out/a.gltf" -f gltf2) || a="fail fail"
  o=$(time_cmd "$EXE" -q "$f" -o "$TMP/out/o.gltf")
  read -r ow oc <<<"$o"; read -r aw ac <<<"$a"
  ratio() { if [ "$2" = fail ]; then echo "-"; else awk -v a="$2" -v o="$1" 'BEGIN {printf "%.1f", (o > 0 ? a / o : 0)}'; fi; }
  rw=$(ratio "$ow" "$aw"); rc=$(ratio "$oc" "$ac")
  short=$rel; [ ${#short} -gt 58 ] && short="...${rel: -55}"
  printf '%-58s %8d %6s | %9s %9s %6s | %8s %8s %6s\n' "$short" "$size" "$faces" "$ow" "$aw" "$rw" "$oc" "$ac" "$rc"
  if [ "$rw" != "-" ]; then worst=$(printf '%s\n%s %s' "$worst" "$rw" "$rel"); fi
done < <(find "$CORPUS" -path "$CORPUS/peers" -prune -o -type f -iname '*.3ds' -print0 | sort -z)
echo
echo "start-up alone (median of $RUNS, wall cpu ms): 3ds2gltf --version ${ours_start}; assimp version ${assimp_start}; /bin/true ${true_start} (process + measurement floor)"
echo "lowest wall ratio: $(printf '%s\n' "$worst" | sed '/^$/d' | sort -n | head -1)"
echo "whole tree: $( s=$(now); "$EXE" -q "$CORPUS" -o "$TMP/tree" >/dev/null 2>&1; e=$(now); awk -v d=$((e - s)) 'BEGIN {printf "%.1f ms", d / 1e6}') for 3ds2gltf DIR -o OUTDIR (all cores)"
