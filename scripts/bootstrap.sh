#!/usr/bin/env bash
# Installs the Debian packages dyngen needs (only those missing), then configures and builds.
# Usage: scripts/bootstrap.sh [cmake --build target...]   (no target: build everything)
# Environment: DYNGEN_BUILD_DIR (default: build), DYNGEN_BUILD_TYPE (default: Release).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${DYNGEN_BUILD_DIR:-$root/build}

"$root/scripts/install_packages.sh"

cmake -S "$root" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE="${DYNGEN_BUILD_TYPE:-Release}" >&2
if [ $# -gt 0 ]; then
  cmake --build "$build_dir" --target "$@" >&2
else
  cmake --build "$build_dir" >&2
fi
