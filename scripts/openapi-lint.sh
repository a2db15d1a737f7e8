#!/usr/bin/env bash
# Lints the OpenAPI document the server really serves with @redocly/cli's
# recommended rules (tools/openapi/: the version is pinned in its lock file).
# Builds nothing: it starts the given server binary on a free loopback port
# with an in-memory job store, fetches GET /v1/openapi.json, stops the server
# and fails on any lint error (warnings are printed, not fatal).
#   scripts/openapi-lint.sh [reachgraph-server]
# The binary defaults to $REACHGRAPH_BUILD_DIR (or build)/server/reachgraph-server.
set -euo pipefail
server="${1:-}"
# A binary given relative to where the script was called from.
if [ -n "$server" ] && [ "${server#/}" = "$server" ]; then server="$(pwd)/$server"; fi
cd "$(dirname "$0")/.."
root="$(pwd)"
server="${server:-${REACHGRAPH_BUILD_DIR:-build}/server/reachgraph-server}"
tools="$root/tools/openapi"
if [ ! -x "$server" ]; then
  echo "openapi-lint: no server binary at $server: build it first (scripts/build.sh)" >&2
  exit 1
fi
if [ ! -d "$tools/node_modules/@redocly/cli" ]; then
  (cd "$tools" && npm ci --no-audit --no-fund --silent)
fi

work="$(mktemp -d)"
pid=""
stop_server() {
  if [ -n "$pid" ]; then
    kill "$pid" 2>/dev/null || true
    wait "$pid" 2>/dev/null || true
    pid=""
  fi
}
trap 'stop_server; rm -rf "$work"' EXIT
# Flags win over REACHGRAPH_* variables; an API key in the caller's
# environment would only make the fetch a 401.
env -u REACHGRAPH_API_KEY "$server" --port 0 --bind 127.0.0.1 --db :memory: --roadmap-dir off \
  --workers 1 >"$work/server.log" 2>&1 &
pid=$!
source "$root/scripts/lib/listening_port.sh"
port=$(listening_port "$work/server.log" "$pid" 200 || true)
if [ -z "$port" ]; then
  echo "openapi-lint: the server did not start:" >&2
  cat "$work/server.log" >&2
  exit 1
fi
curl -fsS --max-time 10 "http://127.0.0.1:$port/v1/openapi.json" -o "$work/served.json"
stop_server
# One line served; indented, a finding's line and column say where it is.
node -e 'const fs = require("fs");
fs.writeFileSync(process.argv[2], JSON.stringify(JSON.parse(fs.readFileSync(process.argv[1], "utf8")), null, 2) + "\n");' \
  "$work/served.json" "$work/openapi.json"

export REDOCLY_TELEMETRY=off REDOCLY_SUPPRESS_UPDATE_NOTICE=true
if (cd "$tools" && npx --no-install redocly lint --config redocly.yaml "$work/openapi.json"); then
  version="$(node -p 'require(process.argv[1]).version' "$tools/node_modules/@redocly/cli/package.json")"
  echo "openapi-lint: /v1/openapi.json has no lint errors (@redocly/cli $version, recommended rules)"
else
  echo "openapi-lint: /v1/openapi.json has lint errors (above)" >&2
  exit 1
fi
