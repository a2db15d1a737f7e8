#!/usr/bin/env bash
# CTest splits a test's name at ';': a Catch2 TEST_CASE whose name holds one
# becomes two names that match no test, run nothing, and pass. None may.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
found=$(grep -rlPz 'TEST_CASE\(\s*"[^"]*;' "$root/tests" --include='*.cc' || true)
if [ -n "$found" ]; then
  echo "TEST_CASE names with ';' (CTest would never run them) in:"
  echo "$found"
  exit 1
fi
echo "test names: none holds ';'"
