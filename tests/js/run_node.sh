#!/usr/bin/env bash
# Runs a Node check: run_node.sh SCRIPT.mjs ARGS...; exit 77 (skip) when node is not installed.
set -euo pipefail
if ! command -v node >/dev/null; then
  echo "$(basename "$1"): SKIP — node is not installed (scripts/setup.sh)"
  exit 77
fi
exec node "$@"
