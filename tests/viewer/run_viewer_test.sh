#!/usr/bin/env bash
# Runs viewer_test.mjs with node; exit 77 (skip) when node is not installed.
set -euo pipefail
if ! command -v node >/dev/null; then
  echo "viewer_test: SKIP — node is not installed (scripts/setup.sh)"
  exit 77
fi
exec node "$(dirname "${BASH_SOURCE[0]}")/viewer_test.mjs" "$@"
