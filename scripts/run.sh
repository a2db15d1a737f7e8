#!/usr/bin/env bash
# The README's main command: installs what is missing, builds, and runs the
# main job: reachgraph-server on the built-in cell with its embedded SQLite
# job store (reachgraph.db here), on 127.0.0.1:8080 unless told otherwise
# (any flag of reachgraph-server may follow, e.g. --port 0).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
build_dir=${REACHGRAPH_BUILD_DIR:-build}
exec "$build_dir/server/reachgraph-server" "$@"
