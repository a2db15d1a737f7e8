#!/usr/bin/env bash
# Formats the C++ sources with Debian 12's clang-format (14) and the
# project's .clang-format. `--check` changes nothing and fails, naming each
# file, when one is not formatted: .ci/run runs it.
set -euo pipefail
cd "$(dirname "$0")/.."
if ! command -v clang-format-14 >/dev/null 2>&1; then
  scripts/install-deps.sh --format
fi
mapfile -t files < <(git ls-files '*.cc' '*.h' ':!:fuzz/corpus/**')
if [ "${1:-}" = "--check" ]; then
  if ! clang-format-14 --dry-run --Werror "${files[@]}" 2>/tmp/reachgraph-format.$$; then
    grep -o '^[^:]*:[0-9]*:[0-9]*: error' /tmp/reachgraph-format.$$ | cut -d: -f1 | sort -u |
      sed 's/^/format: not formatted: /'
    rm -f /tmp/reachgraph-format.$$
    echo "format: run scripts/format.sh" >&2
    exit 1
  fi
  rm -f /tmp/reachgraph-format.$$
  echo "format: ${#files[@]} files formatted"
else
  clang-format-14 -i "${files[@]}"
fi
