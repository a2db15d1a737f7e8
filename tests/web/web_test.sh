#!/usr/bin/env bash
# Usage: web_test.sh bundle SOURCE_DIR | viewer SOURCE_DIR BUILD_DIR
# Installs the page's npm packages (once, from web/package-lock.json), then
# either checks that web/dist is what web/src builds to (the served bundle
# matches its sources) or drives the page in Debian's Chromium.
set -euo pipefail
mode=$1
source_dir=$2
web="$source_dir/web"
if [ ! -d "$web/node_modules/esbuild" ] || [ ! -d "$web/node_modules/playwright-core" ]; then
  (cd "$web" && npm ci --no-audit --no-fund --silent)
fi
case "$mode" in
  bundle) exec node "$web/build.mjs" --check ;;
  viewer) exec node "$source_dir/tests/web/viewer_test.mjs" "$3" ;;
  *) echo "web_test.sh: unknown mode $mode" >&2; exit 2 ;;
esac
