#!/usr/bin/env bash
# Prints reachgraph's Table I beside the paper's: builds if needed, then runs
# the plan of each paper-like example with both planners.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${REACHGRAPH_BUILD_DIR:-build}
[ -x "$build_dir/bench/table1_bench" ] || scripts/build.sh >/dev/null
"$build_dir/bench/table1_bench" examples
