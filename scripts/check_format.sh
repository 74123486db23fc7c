#!/usr/bin/env bash
# Every tracked C and C++ file against the project's .clang-format, with clang-format 14 (the
# version the tree is formatted with: another version formats some constructs differently).
# Prints each file that differs and how many places, and exits 1 if any does.
# usage: scripts/check_format.sh [--fix] [FILE...]
#   FILE...  check only these (default: every tracked *.c, *.cc, *.cpp, *.h, *.hpp)
#   --fix    rewrite the files in place instead (clang-format -i, the same style)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"
fix=0
if [ "${1:-}" = --fix ]; then fix=1; shift; fi
cf="${CLANG_FORMAT:-$(command -v clang-format-14 || true)}"
if [ -z "$cf" ] || ! "$cf" --version | grep -q 'version 14\.'; then
  echo "check_format: clang-format 14 not found (Debian package clang-format-14; CLANG_FORMAT=PATH names one)" >&2
  exit 1
fi
files=("$@")
if [ ${#files[@]} -eq 0 ]; then
  mapfile -t files < <(git ls-files -- '*.c' '*.cc' '*.cpp' '*.h' '*.hpp')
fi
if ((fix)); then
  "$cf" -i --style=file "${files[@]}"
  exit 0
fi
# One clang-format process for every file; each place that differs is one warning line.
report="$("$cf" --style=file --dry-run "${files[@]}" 2>&1 | sed -n 's/^\([^:]*\):[0-9]*:[0-9]*: warning: code should be clang-formatted.*/\1/p' \
  | sort | uniq -c)"
if [ -n "$report" ]; then
  echo "$report" | awk '{print $2 ": " $1 " places differ from .clang-format"}'
  bad="$(echo "$report" | wc -l)"
  echo "check_format: $bad of ${#files[@]} files are not formatted (scripts/check_format.sh --fix FILE... formats them)"
  exit 1
fi
echo "check_format: ${#files[@]} files follow .clang-format"
