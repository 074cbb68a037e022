#!/usr/bin/env bash
# Configures and builds the project into build/ (Ninja, RelWithDebInfo unless BUILD_TYPE says).
#   tools/build.sh [extra cmake args...]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${ORCHARD_BUILD_DIR:-$root/build}
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE="${BUILD_TYPE:-RelWithDebInfo}" "$@"
cmake --build "$build" -j "${JOBS:-$(nproc)}"
