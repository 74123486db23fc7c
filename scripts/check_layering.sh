#!/usr/bin/env bash
# The include layering of cmake/layering.txt: every #include of a project header in src/,
# converters/ and samples/ must name the file's own module or one its line allows, and each
# third-party header listed there may be included only by the modules named for it. Prints one
# line per crossing (file:line, the include, the rule it breaks) and exits 1 if there is any.
# usage: scripts/check_layering.sh [REPO_ROOT]
set -euo pipefail
root="${1:-$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)}"
cd "$root"
table=cmake/layering.txt

declare -A allowed=() third=()
while IFS= read -r line; do
  line="${line%%#*}"
  [[ "$line" =~ ^[[:space:]]*$ ]] && continue
  key="${line%%:*}" && key="${key//[[:space:]]/}"
  deps="${line#*:}" && deps="$(echo $deps)"
  if [[ "$key" == \<* ]]; then third["${key#<}"]=" $deps "; else allowed["$key"]=" $deps "; fi
done <"$table"

module_of() {  # the module a path belongs to
  case "$1" in
    src/*) local rest="${1#src/}"; echo "${rest%%/*}" ;;
    converters/*) echo converters ;;
    samples/*) echo samples ;;
  esac
}

bad=0
# Every folder of src/ needs a line: a new module must state what it may include.
for d in src/*/; do
  m="$(basename "$d")"
  if [[ -z "${allowed[$m]+x}" ]]; then
    echo "$table: no line for module '$m' (src/$m/): add one naming the modules it may include"
    bad=1
  fi
done

while IFS= read -r -d '' f; do
  m="$(module_of "$f")"
  while IFS= read -r line; do
    n="${line%%:*}" line="${line#*:}"
    [[ "$line" =~ ^[[:space:]]*#[[:space:]]*include[[:space:]]*([\"\<])([^\"\>]+)[\"\>] ]] || continue
    kind="${BASH_REMATCH[1]}" inc="${BASH_REMATCH[2]}"
    if [[ "$kind" == '"' ]]; then
      [[ "$inc" == */* ]] || continue  # a header of the same folder
      dep="${inc%%/*}"
      [[ "$dep" == p3ds || "$dep" == "$m" ]] && continue
      [[ -d "src/$dep" ]] || continue  # not a module (e.g. a test-only folder)
      if [[ "${allowed[$m]:-}" != *" $dep "* ]]; then
        echo "$f:$n: #include \"$inc\" crosses the layering: $m may include only {$(echo ${allowed[$m]})} ($table)"
        bad=1
      fi
    else
      for prefix in "${!third[@]}"; do
        [[ "$inc" == "${prefix%>}"* ]] || continue
        if [[ "${third[$prefix]}" != *" $m "* ]]; then
          echo "$f:$n: #include <$inc> crosses the layering: only {$(echo ${third[$prefix]})} may include <$prefix ($table)"
          bad=1
        fi
      done
    fi
  done < <(grep -nE '^[[:space:]]*#[[:space:]]*include' "$f" || true)
done < <(find src converters samples -type f \( -name '*.h' -o -name '*.hpp' -o -name '*.c' -o -name '*.cc' \
           -o -name '*.cpp' \) -print0 | sort -z)

if ((bad)); then
  echo "layering: includes cross the allowed dependencies (above)"
  exit 1
fi
echo "layering: every include follows $table"
