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
modules="$(cd src && printf '%s\n' */ | tr -d /)"

find src converters samples -type f \( -name '*.h' -o -name '*.hpp' -o -name '*.c' -o -name '*.cc' \
  -o -name '*.cpp' \) -print0 | sort -z | xargs -0 awk -v table="$table" -v modules="$modules" '
  BEGIN {
    n = split(modules, ms, "\n")
    for (i = 1; i <= n; ++i) if (ms[i] != "") is_module[ms[i]] = 1
    while ((getline line < table) > 0) {
      sub(/#.*/, "", line)
      if (line !~ /:/) continue
      key = line; sub(/:.*/, "", key); gsub(/[ \t]/, "", key)
      deps = line; sub(/^[^:]*:/, "", deps); gsub(/[ \t]+/, " ", deps); sub(/^ /, "", deps); sub(/ $/, "", deps)
      if (key ~ /^</) { third[substr(key, 2)] = " " deps " " }
      else { allowed[key] = " " deps " "; listed[key] = 1 }
    }
    for (m in is_module)
      if (!(m in listed)) {
        printf "%s: no line for module \047%s\047 (src/%s/): add one naming the modules it may include\n", table, m, m
        bad = 1
      }
  }
  FNR == 1 {
    mod = FILENAME
    if (mod ~ /^src\//) { sub(/^src\//, "", mod); sub(/\/.*/, "", mod) }
    else if (mod ~ /^converters\//) mod = "converters"
    else if (mod ~ /^samples\//) mod = "samples"
  }
  /^[ \t]*#[ \t]*include[ \t]*"[^"]*\/[^"]*"/ {
    inc = $0; sub(/^[^"]*"/, "", inc); sub(/".*/, "", inc)
    dep = inc; sub(/\/.*/, "", dep)
    if (dep != "p3ds" && dep != mod && (dep in is_module) && index(allowed[mod], " " dep " ") == 0) {
      d = allowed[mod]; gsub(/^ | $/, "", d)
      printf "%s:%d: #include \"%s\" crosses the layering: %s may include only {%s} (%s)\n", FILENAME, FNR, inc, mod, d, table
      bad = 1
    }
    next
  }
  /^[ \t]*#[ \t]*include[ \t]*</ {
    inc = $0; sub(/^[^<]*</, "", inc); sub(/>.*/, "", inc)
    for (p in third) {
      q = p; sub(/>$/, "", q)
      if (substr(inc, 1, length(q)) == q && index(third[p], " " mod " ") == 0) {
        d = third[p]; gsub(/^ | $/, "", d)
        printf "%s:%d: #include <%s> crosses the layering: only {%s} may include <%s (%s)\n", FILENAME, FNR, inc, d, p, table
        bad = 1
      }
    }
  }
  END { exit bad ? 1 : 0 }
' && { echo "layering: every include follows $table"; exit 0; }
echo "layering: includes cross the allowed dependencies (above)"
exit 1
