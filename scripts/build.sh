#!/usr/bin/env bash
# Configures and builds reachgraph (Release) into build/, with every core.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${REACHGRAPH_BUILD_DIR:-build}
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build_dir" -j"$(nproc)"
