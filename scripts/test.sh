#!/usr/bin/env bash
# The README's test command: installs what is missing, builds, and runs the
# whole suite (Catch2 unit and integration tests through CTest).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
build_dir=${REACHGRAPH_BUILD_DIR:-build}
ctest --test-dir "$build_dir" --output-on-failure -j"$(nproc)"
