#!/usr/bin/env bash
# Installs the Debian 12 packages reachgraph builds against, and only those
# that are missing, so a machine that already has them pays nothing.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libeigen3-dev libompl-dev libfcl-dev liburdfdom-dev libtinyxml-dev libassimp-dev
  # OMPL's CMake config names these Boost libraries; libompl-dev omits them.
  libboost-serialization-dev libboost-filesystem-dev libboost-system-dev
  nlohmann-json3-dev libcli11-dev catch2
  libcpp-httplib-dev libsqlite3-dev libspdlog-dev
  # libpq: the job store that several replicas share (--db postgresql://...).
  libpq-dev
  # SHA-256 (libcrypto) for the keys of caches shared by all clients.
  libssl-dev
  graphviz curl
)

# `--build-only` (the Docker image's build stage): what building needs, not
# what the tests run on (Chromium, Node.js: the web page is checked in built).
build_only=false
if [ "${1:-}" = "--build-only" ]; then build_only=true; fi
# The web page's browser tests (tests/web): Playwright drives this Chromium.
if ! $build_only; then packages+=(chromium); fi
# The PostgreSQL job store's tests start a server of their own from these
# binaries (scripts/test-postgres.sh).
if ! $build_only; then packages+=(postgresql); fi

# `--sanitizers`: also clang with its sanitizer and libFuzzer runtimes, for
# scripts/sanitize.sh (the fuzzers and the suite under ASan and UBSan).
if [ "${1:-}" = "--sanitizers" ]; then
  packages+=(clang-16 libclang-rt-16-dev llvm-16)  # llvm-16: the symbolizer for reports
fi

# `--format`: clang-format, for scripts/format.sh (and its check in .ci/run).
if [ "${1:-}" = "--format" ]; then
  packages+=(clang-format-14)
fi

# `--tidy`: clang-tidy, for scripts/tidy.sh (run by .ci/run).
if [ "${1:-}" = "--tidy" ]; then
  packages+=(clang-tidy-14)
fi

# Node.js runs the schema tests (ajv from npm), builds the web page and
# drives its browser tests; any node will do, so Debian's
# is installed only where none is on the PATH.
if ! $build_only && { ! command -v node >/dev/null 2>&1 || ! command -v npm >/dev/null 2>&1; }; then
  packages+=(nodejs npm)
fi

missing=()
for package in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$package")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
