#!/usr/bin/env bash
# clang-tidy (Debian 12's, 14) over the product's sources, planning/, api/,
# server/ and cli/, with the repository's .clang-tidy: bugprone, performance,
# a few modernize checks and the naming rules, each finding an error.
# .ci/run runs it. It reads the build's compile_commands.json: `build/`, or
# the directory given (or REACHGRAPH_BUILD_DIR), configured here when it is
# not.
#   scripts/tidy.sh [build_dir]
set -euo pipefail
cd "$(dirname "$0")/.."
root="$(pwd)"
build="${1:-${REACHGRAPH_BUILD_DIR:-build}}"
if ! command -v run-clang-tidy-14 >/dev/null 2>&1; then
  scripts/install-deps.sh --tidy
fi
if [ ! -f "$build/compile_commands.json" ]; then
  cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
fi
log="$(mktemp)"
trap 'rm -f "$log"' EXIT
if run-clang-tidy-14 -p "$build" -quiet -j "$(nproc)" \
  "$root/(planning|api|server|cli)/.*\.cc$" >"$log" 2>&1; then
  echo "tidy: $(grep -c '^clang-tidy-14' "$log") files clean"
else
  sed 's/\x1b\[[0-9;]*m//g' "$log" | grep -E -A3 '(warning|error):' >&2 || cat "$log" >&2
  echo "tidy: findings above; fix them, or mark one that is meant with a NOLINT that says why" >&2
  exit 1
fi
