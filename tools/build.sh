#!/usr/bin/env bash
# Configures and builds the project into build/ (Ninja, RelWithDebInfo unless BUILD_TYPE says,
# warnings as errors unless ORCHARD_WERROR=OFF). tools/run-mission.sh and tools/run-tests.sh
# both build through here with the same settings, so the second of them rebuilds nothing.
# ccache is used when installed.
#   tools/build.sh [extra cmake args...]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${ORCHARD_BUILD_DIR:-$root/build}
launcher=()
if command -v ccache > /dev/null && [ -z "${CMAKE_CXX_COMPILER_LAUNCHER:-}" ]; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi
# The precompiled headers (ORCHARD_PCH, cmake/pch/) are cached by ccache only with these
# sloppiness settings (ccache's manual, "Precompiled headers").
export CCACHE_SLOPPINESS=${CCACHE_SLOPPINESS:-pch_defines,time_macros,include_file_mtime,include_file_ctime}
mkdir -p "$build"
# Configure output goes to a file (shown in full when configuring fails).
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE="${BUILD_TYPE:-RelWithDebInfo}" \
  -DORCHARD_WERROR="${ORCHARD_WERROR:-ON}" "${launcher[@]}" "$@" > "$build/configure.log" 2>&1 \
  || { cat "$build/configure.log"; echo "build: configuring failed (see above)" >&2; exit 1; }
cmake --build "$build" -j "${JOBS:-$(nproc)}"
