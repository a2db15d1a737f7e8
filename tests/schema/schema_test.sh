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
port=""
for _ in $(seq 1 100); do
  port=$(grep -o '127.0.0.1:[0-9]*' "$work/log" | head -1 | cut -d: -f2 || true)
  [ -n "$port" ] && break
  sleep 0.05
done
[ -n "$port" ] || { echo "server did not start"; cat "$work/log"; exit 1; }
node "$here/validate_responses.mjs" "$port" "$source_dir/schemas" "$source_dir/examples"
