#!/usr/bin/env bash
# Usage: schema_test.sh REACHGRAPH_SERVER SOURCE_DIR
# Installs ajv from npm (once, from the committed lock file), starts a server
# on a free port and validates its real responses against schemas/.
set -euo pipefail
server=$1
source_dir=$2
here="$source_dir/tests/schema"
if [ ! -d "$here/node_modules/ajv" ]; then
  (cd "$here" && npm ci --no-audit --no-fund --silent)
fi
work=$(mktemp -d)
"$server" --port 0 --db "$work/jobs.db" >"$work/log" 2>&1 &
pid=$!
disown $pid
trap 'kill -9 $pid 2>/dev/null; rm -rf "$work"' EXIT
source "$source_dir/scripts/lib/listening_port.sh"
port=$(listening_port "$work/log" "$pid" 100) || { echo "server did not start"; cat "$work/log"; exit 1; }
node "$here/validate_responses.mjs" "$port" "$source_dir/schemas" "$source_dir/examples"
