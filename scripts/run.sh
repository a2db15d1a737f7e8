#!/usr/bin/env bash
# The README's main command: installs what is missing, builds, and runs the
# main job on the built-in cell: the task graph and task sequence of the
# experiment-1 scene (the HTTP service takes over with issue 5).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
build_dir=${REACHGRAPH_BUILD_DIR:-build}
"$build_dir/cli/reachgraph" plan "${1:-examples/experiment1.json}"
