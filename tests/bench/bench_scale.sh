#!/bin/bash
# bench_scale.sh [BUILD] [RUNS] [WORK]  — a benchmark, not a test (docs/PERFORMANCE.md, "Scale").
# Measures what a user waits for, from process start, with the peers in the same run:
#  - the inputs, written by the project's chunk writer (BUILD/tests/bench/make_scale_inputs):
#    WORK/big.3ds (49 meshes of 60,000 points, 65,000 faces, then 200 materials last: ~103 MB)
#    and WORK/tree (10,000 small files in 100 folders);
#  - `phong3ds dump --materials big.3ds`: time and peak resident memory, taking turns with
#    dump_floor (dump_floor.c: the same chunk reads and as many bytes written, nothing decoded);
#  - `phong3ds dump --json big.3ds` against lib3ds_read (lib3ds_read.c, linked here with
#    Debian's lib3ds-dev: lib3ds_file_load decodes the whole file, then a JSON summary);
#  - `3ds2gltf big.3ds -o big.glb` against `assimp export big.3ds big.glb -f glb2`
#    (assimp-utils), and the conversion's peak memory over the size of the .glb it wrote;
#  - `3ds2gltf tree -o OUT -j 2` in files per second (and, for scale, `assimp export` of the
#    first 200 files, one process per file, two at a time with xargs -P 2);
#  - `phong3ds swatch` of the 256² 16 spp sample slot, from process start to the PNG on disk.
# Each command runs RUNS times (default 5; assimp on the big file ASSIMP_RUNS times, default 3,
# and the trees 3 times), the two commands of a comparison taking turns (ours, peer, ours, ...)
# so that a busy moment hits both; medians are printed. WORK (kept when given) holds the inputs
# for the next run, which then needs no make_scale_inputs. Timing: tests/gltf/spawn_time.c (posix_spawn + wait4: wall, CPU,
# peak RSS and minor faults of the child). The inputs are in the page cache (written just
# before, or kept in WORK from an earlier run): these are warm-cache figures.
# Needs: cc, lib3ds-dev, assimp-utils; BUILD with phong3ds, 3ds2gltf and make_scale_inputs.
set -u
BUILD=${1:-build}
RUNS=${2:-5}
HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
P3=$BUILD/src/cli/phong3ds
CONV=$BUILD/converters/3ds2gltf/3ds2gltf
GEN=$BUILD/tests/bench/make_scale_inputs
for x in "$P3" "$CONV"; do [ -x "$x" ] || { echo "not built: $x"; exit 1; }; done
command -v cc >/dev/null || { echo "cc not found"; exit 1; }
command -v assimp >/dev/null || { echo "assimp (assimp-utils) not installed"; exit 1; }
KEEP=0
if [ $# -ge 3 ]; then WORK=$3; KEEP=1; mkdir -p "$WORK"; else WORK=$(mktemp -d); fi
TOOLS=$(mktemp -d)
trap 'rm -rf "$TOOLS"; [ $KEEP = 1 ] || rm -rf "$WORK"' EXIT
cc -O2 -o "$TOOLS/spawn_time" "$HERE/../gltf/spawn_time.c" || { echo "could not build spawn_time.c"; exit 1; }
cc -O2 -o "$TOOLS/lib3ds_read" "$HERE/lib3ds_read.c" -l3ds || { echo "could not build lib3ds_read.c (lib3ds-dev)"; exit 1; }
cc -O2 -static -o "$TOOLS/dump_floor" "$HERE/dump_floor.c" 2>/dev/null || cc -O2 -o "$TOOLS/dump_floor" "$HERE/dump_floor.c" ||
  { echo "could not build dump_floor.c"; exit 1; }
ST=$TOOLS/spawn_time
DF=$TOOLS/dump_floor
L3=$TOOLS/lib3ds_read

BIG=$WORK/big.3ds
TREE=$WORK/tree
if [ ! -s "$BIG" ] || [ ! -f "$TREE/d99/f09999.3ds" ]; then
  [ -x "$GEN" ] || { echo "not built: $GEN"; exit 1; }
  [ -s "$BIG" ] || "$GEN" big "$BIG" || exit 1
  [ -f "$TREE/d99/f09999.3ds" ] || { rm -rf "$TREE"; "$GEN" tree "$TREE" || exit 1; }
fi
NFILES=$(find "$TREE" -type f -name '*.3ds' | wc -l)
BIGSIZE=$(stat -c %s "$BIG")

# run_once ARRAY_PREFIX CMD...: appends wall ns, cpu ns, rss KiB, faults to ${PREFIX}_w/_c/_r/_f;
# returns the command's status.
run_once() {
  local -n w_=${1}_w c_=${1}_c r_=${1}_r f_=${1}_f
  shift
  local wall cpu st rss flt
  read -r wall cpu st rss flt < <("$ST" "$@")
  w_+=("$wall"); c_+=("$cpu"); r_+=("$rss"); f_+=("$flt")
  return "${st:-1}"
}
med() { printf '%s\n' "$@" | sort -n | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR+1)/2] : (a[NR/2] + a[NR/2+1]) / 2}'; }
ms() { awk -v x="$(med "$@")" 'BEGIN {printf "%.1f", x / 1e6}'; }
mib() { awk -v x="$(med "$@")" 'BEGIN {printf "%.1f", x / 1024}'; }
num() { med "$@" | awk '{printf "%d", $1}'; }
reset() { for v in "$@"; do eval "${v}_w=() ${v}_c=() ${v}_r=() ${v}_f=()"; done; }
fail() { echo "FAILED: $*"; exit 2; }

echo "load: $(uptime)"
echo "inputs: $BIG ($BIGSIZE bytes), $TREE ($NFILES files, $(du -sb "$TREE" | cut -f1) bytes)"
echo
echo "| what | ours ms | ours peak MiB | ours faults | peer | peer ms | peer peak MiB | peer / ours (time) |"
echo "|---|---|---|---|---|---|---|---|"

reset T
for ((i = 0; i < RUNS; ++i)); do run_once T /bin/true; done
echo "| /bin/true (process + measurement floor) | $(ms "${T_w[@]}") | $(mib "${T_r[@]}") | $(num "${T_f[@]}") | | | | |"

reset A B
TEXT_BYTES=$("$P3" dump --materials "$BIG" | wc -c)
for ((i = 0; i < RUNS; ++i)); do
  run_once A "$P3" dump --materials "$BIG" || fail dump --materials
  run_once B "$DF" "$BIG" "$TEXT_BYTES" || fail dump_floor
done
echo "| \`phong3ds dump --materials\` big.3ds (target ≤ 5 ms, ≤ 20 MiB) | $(ms "${A_w[@]}") | $(mib "${A_r[@]}") | $(num "${A_f[@]}") | dump_floor (its reads and $TEXT_BYTES bytes written, nothing decoded; lib3ds has no partial read) | $(ms "${B_w[@]}") | $(mib "${B_r[@]}") | |"

reset A B
for ((i = 0; i < RUNS; ++i)); do
  run_once A "$P3" dump --json "$BIG" || fail dump --json
  run_once B "$L3" "$BIG" || fail lib3ds_read
done
r=$(awk -v a="$(med "${A_w[@]}")" -v b="$(med "${B_w[@]}")" 'BEGIN {printf "%.1f", b / a}')
echo "| \`phong3ds dump --json\` big.3ds (target ≥ 10× lib3ds) | $(ms "${A_w[@]}") | $(mib "${A_r[@]}") | $(num "${A_f[@]}") | lib3ds_file_load + JSON summary | $(ms "${B_w[@]}") | $(mib "${B_r[@]}") | **${r}×** |"

reset A B
AR=${ASSIMP_RUNS:-3}
AR=$((RUNS < AR ? RUNS : AR))
osize=0
for ((i = 0; i < RUNS; ++i)); do
  rm -f "$WORK/ours.glb"
  run_once A "$CONV" -q "$BIG" -o "$WORK/ours.glb" || fail 3ds2gltf
  osize=$(stat -c %s "$WORK/ours.glb")
  if ((i < AR)); then rm -f "$WORK/assimp.glb"; run_once B assimp export "$BIG" "$WORK/assimp.glb" -f glb2 || fail assimp export; fi
done
asize=$(stat -c %s "$WORK/assimp.glb")
r=$(awk -v a="$(med "${A_w[@]}")" -v b="$(med "${B_w[@]}")" 'BEGIN {printf "%.1f", b / a}')
echo "| \`3ds2gltf\` big.3ds → .glb (target ≥ 20× Assimp) | $(ms "${A_w[@]}") | $(mib "${A_r[@]}") | $(num "${A_f[@]}") | \`assimp export -f glb2\` | $(ms "${B_w[@]}") | $(mib "${B_r[@]}") | **${r}×** |"
pk=$(awk -v r="$(med "${A_r[@]}")" -v o="$osize" 'BEGIN {printf "%.2f", r * 1024 / o}')
pa=$(awk -v r="$(med "${B_r[@]}")" -v o="$asize" 'BEGIN {printf "%.2f", r * 1024 / o}')
echo "| conversion peak memory / output size (target ≤ 2) | **${pk}** ($osize B .glb) | | | Assimp | ${pa} ($asize B .glb) | | |"
rm -f "$WORK/ours.glb" "$WORK/assimp.glb"

reset A B
TR=$((RUNS < 3 ? RUNS : 3))
for ((i = 0; i < TR; ++i)); do
  rm -rf "$WORK/tree_out"
  run_once A "$CONV" -q -j 2 "$TREE" -o "$WORK/tree_out" || fail 3ds2gltf tree
done
got=$(find "$WORK/tree_out" -type f -name '*.gltf' | wc -l)
[ "$got" = "$NFILES" ] || fail "tree: $got outputs for $NFILES inputs"
rm -rf "$WORK/tree_out"
NA=200
for ((i = 0; i < TR; ++i)); do
  rm -rf "$WORK/assimp_out" && mkdir "$WORK/assimp_out"
  run_once B sh -c "find '$TREE' -name '*.3ds' | sort | head -n $NA | xargs -P 2 -I{} sh -c 'assimp export \"\$1\" \"$WORK/assimp_out/\$(basename \"\$1\" .3ds).gltf\" -f gltf2 >/dev/null' _ {}" ||
    fail assimp tree
done
rm -rf "$WORK/assimp_out"
fa=$(awk -v n="$NFILES" -v t="$(med "${A_w[@]}")" 'BEGIN {printf "%.0f", n / (t / 1e9)}')
fb=$(awk -v n="$NA" -v t="$(med "${B_w[@]}")" 'BEGIN {printf "%.0f", n / (t / 1e9)}')
r=$(awk -v a="$fa" -v b="$fb" 'BEGIN {printf "%.1f", a / b}')
echo "| \`3ds2gltf tree -o OUT -j 2\`, $NFILES files: **$fa files/s** (target ≥ 1000) | $(ms "${A_w[@]}") | $(mib "${A_r[@]}") | $(num "${A_f[@]}") | \`assimp export\` per file, xargs -P 2, first $NA files: $fb files/s | $(ms "${B_w[@]}") | $(mib "${B_r[@]}") | **${r}×** (files/s) |"

reset A
for ((i = 0; i < RUNS; ++i)); do
  rm -f "$WORK/swatch.png"
  run_once A "$P3" swatch --params 'specular_level=1,glossiness=0.3' --size 256 --spp 16 -o "$WORK/swatch.png" || fail swatch
  [ -s "$WORK/swatch.png" ] || fail "swatch: no PNG"
done
rm -f "$WORK/swatch.png"
echo "| \`phong3ds swatch\` 256² 16 spp, start to PNG on disk (target ≤ 20 ms) | $(ms "${A_w[@]}") | $(mib "${A_r[@]}") | $(num "${A_f[@]}") | | | | |"
echo
echo "medians of $RUNS runs (assimp on big.3ds and both trees: $AR / $TR); load after: $(uptime | sed 's/.*load/load/')"
