#!/usr/bin/env bash
# Usage: web_test.sh bundle SOURCE_DIR | viewer SOURCE_DIR BUILD_DIR
#                    | types SOURCE_DIR BUILD_DIR
# Installs the page's npm packages (once, from web/package-lock.json), then
# checks that web/dist is what web/src builds to (the served bundle matches
# its sources), drives the page in Debian's Chromium, or checks the page's
# API types against the document a server built from this tree serves.
set -euo pipefail
mode=$1
source_dir=$2
web="$source_dir/web"
if [ ! -d "$web/node_modules/esbuild" ] || [ ! -d "$web/node_modules/playwright-core" ] ||
  [ ! -d "$web/node_modules/openapi-typescript" ]; then
  (cd "$web" && npm ci --no-audit --no-fund --silent)
fi
case "$mode" in
  bundle) exec node "$web/build.mjs" --check ;;
  viewer) exec node "$source_dir/tests/web/viewer_test.mjs" "$3" ;;
  types)
    work=$(mktemp -d)
    "$3/server/reachgraph-server" --port 0 --db :memory: --roadmap-dir off >"$work/log" 2>&1 &
    pid=$!
    trap 'kill $pid 2>/dev/null; rm -rf "$work"' EXIT
    source "$source_dir/scripts/lib/listening_port.sh"
    port=$(listening_port "$work/log" "$pid" 100) ||
      { echo "server did not start"; cat "$work/log"; exit 1; }
    (cd "$web" && node api_types.mjs "http://127.0.0.1:$port" --check)
    ;;
  *) echo "web_test.sh: unknown mode $mode" >&2; exit 2 ;;
esac
