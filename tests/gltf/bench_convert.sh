#!/bin/bash
# bench_convert.sh [3DS2GLTF] [CORPUS] [RUNS]  — a benchmark, not a test.
# Converts every .3ds file of the corpus with 3ds2gltf and with `assimp export IN OUT -f gltf2`
# (Debian assimp-utils) in the same run, RUNS times each (default 5), the two tools taking turns
# (ours, assimp, ours, ...), and prints for each the median wall time (process start-up
# included: that is what a user waits for), the median CPU time (user + system of the child),
# the ratios assimp / ours, and each tool's start-up alone (`--version` / `assimp version`) with
# /bin/true as the floor of the measurement itself.
# The I/O floor: io_floor.c (compiled here, statically when the system can) reads each file and
# writes a .bin and a .gltf of its size through temporary names renamed into place, and nothing
# else. It takes its turn with the two tools; "ceiling" = Assimp's time over the floor's, the
# highest ratio any converter that reads the input and writes both outputs can reach here.
# Timing: spawn_time.c (compiled here with cc) posix_spawns the command and wait4s for it; wall
# and CPU come from the same run, and the harness adds no process of its own inside the timed
# interval (timing with `date` before and after did: two more fork + exec, ~10 ms on a busy VM).
# Each run writes into a fresh folder (both tools), so 3ds2gltf's rename-into-place (its
# whole-or-nothing output) does not replace an existing file; replacing one makes ext4 flush the
# data first (auto_da_alloc), a few ms per file more.
# Files neither tool can read (the 0-byte and the non-3DS file) are listed and skipped.
set -u
EXE=${1:-build/converters/3ds2gltf/3ds2gltf}
CORPUS=${2:-../shared/corpus}
RUNS=${3:-5}
HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
command -v assimp >/dev/null || { echo "assimp (assimp-utils) not installed"; exit 1; }
command -v cc >/dev/null || { echo "cc not found: needed to build the timing helper spawn_time.c"; exit 1; }
[ -x "$EXE" ] || { echo "3ds2gltf not found at $EXE"; exit 1; }
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
cc -O2 -o "$TMP/spawn_time" "$HERE/spawn_time.c" || { echo "could not build spawn_time.c"; exit 1; }
ST=$TMP/spawn_time
cc -O2 -static -o "$TMP/io_floor" "$HERE/io_floor.c" 2>/dev/null || cc -O2 -o "$TMP/io_floor" "$HERE/io_floor.c" ||
  { echo "could not build io_floor.c"; exit 1; }
FLOOR=$TMP/io_floor

# median of the arguments (ns) in ms with 2 decimals
median_ms() { printf '%s\n' "$@" | sort -n | awk '{a[NR]=$1} END {m = (NR % 2) ? a[(NR+1)/2] : (a[NR/2] + a[NR/2+1]) / 2; printf "%.2f", m / 1e6}'; }
# run_once VAR_WALL VAR_CPU CMD...: appends the run's wall and CPU ns to the named arrays;
# returns 1 if the command failed.
run_once() {
  local -n w_=$1 c_=$2
  shift 2
  rm -rf "$TMP/out" && mkdir "$TMP/out"  # fresh outputs (not timed)
  local wall cpu st
  read -r wall cpu st _ < <("$ST" "$@")
  w_+=("$wall"); c_+=("$cpu")
  [ "$st" = 0 ]
}
time_cmd() {  # prints "WALL_MS CPU_MS" (medians of RUNS runs of "$@"); returns 1 if it ever failed
  local t=() c=() ok=0
  for ((i = 0; i < RUNS; ++i)); do run_once t c "$@" || ok=1; done
  echo "$(median_ms "${t[@]}") $(median_ms "${c[@]}")"
  return $ok
}

true_start=$(time_cmd /bin/true)
ours_start=$(time_cmd "$EXE" --version)
assimp_start=$(time_cmd assimp version)
printf '%-58s %8s %6s | %9s %9s %6s | %8s %7s | %8s %8s %6s\n' file bytes tris "ours_wall" "asmp_wall" ratio "io_floor" ceiling "ours_cpu" "asmp_cpu" ratio
worst=""
ceilings=""
while IFS= read -r -d '' f; do
  rel=${f#"$CORPUS"/}
  size=$(stat -c %s "$f")
  if ! "$EXE" -q "$f" -o "$TMP/probe.gltf" 2>/dev/null; then
    echo "skipped (not a 3DS file): $rel"; continue
  fi
  faces=$("$EXE" -v "$f" -o "$TMP/probe.gltf" 2>&1 | sed -n 's/.* \([0-9]*\) triangles.*/\1/p' | tail -1)
  ow_=() oc_=() aw_=() ac_=() fw_=() fc_=() afail=0
  for ((r = 0; r < RUNS; ++r)); do  # the tools take turns, so a busy moment hits all three
    run_once ow_ oc_ "$EXE" -q "$f" -o "$TMP/out/o.gltf"
    run_once aw_ ac_ assimp export "$f" "$TMP/out/a.gltf" -f gltf2 || afail=1
    run_once fw_ fc_ "$FLOOR" "$f" "$TMP/out/f.gltf"
  done
  ow=$(median_ms "${ow_[@]}"); oc=$(median_ms "${oc_[@]}"); fw=$(median_ms "${fw_[@]}")
  if [ $afail = 0 ]; then aw=$(median_ms "${aw_[@]}"); ac=$(median_ms "${ac_[@]}"); else aw=fail; ac=fail; fi
  ratio() { if [ "$2" = fail ]; then echo "-"; else awk -v a="$2" -v o="$1" 'BEGIN {printf "%.1f", (o > 0 ? a / o : 0)}'; fi; }
  rw=$(ratio "$ow" "$aw"); rc=$(ratio "$oc" "$ac"); cw=$(ratio "$fw" "$aw")
  short=$rel; [ ${#short} -gt 58 ] && short="...${rel: -55}"
  printf '%-58s %8d %6s | %9s %9s %6s | %8s %7s | %8s %8s %6s\n' "$short" "$size" "$faces" "$ow" "$aw" "$rw" "$fw" "$cw" "$oc" "$ac" "$rc"
  if [ "$rw" != "-" ]; then worst=$(printf '%s\n%s %s' "$worst" "$rw" "$rel"); ceilings=$(printf '%s\n%s %s' "$ceilings" "$cw" "$rel"); fi
done < <(find "$CORPUS" -path "$CORPUS/peers" -prune -o -type f -iname '*.3ds' -print0 | sort -z)
echo
echo "start-up alone (median of $RUNS, wall cpu ms): 3ds2gltf --version ${ours_start}; assimp version ${assimp_start}; /bin/true ${true_start} (process + measurement floor)"
echo "lowest wall ratio: $(printf '%s\n' "$worst" | sed '/^$/d' | sort -n | head -1)"
echo "lowest ceiling (assimp / io_floor): $(printf '%s\n' "$ceilings" | sed '/^$/d' | sort -n | head -1)"
rm -rf "$TMP/tree"
read -r tw tc tst _ < <("$ST" "$EXE" -q "$CORPUS" -o "$TMP/tree")
echo "whole tree: $(awk -v d="$tw" -v c="$tc" 'BEGIN {printf "%.1f ms wall, %.1f ms CPU", d / 1e6, c / 1e6}') for 3ds2gltf DIR -o OUTDIR (all cores, exit $tst)"
