#!/usr/bin/env bash
# The README's test command: installs dependencies, configures, builds, runs every test.
# Exits non-zero on any failure.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/tools/install-deps.sh"
"$root/tools/build.sh"   # same settings as tools/run-mission.sh: no rebuild after it
cd "${ORCHARD_BUILD_DIR:-$root/build}"
ctest --output-on-failure -j "${JOBS:-$(nproc)}" --timeout 600
