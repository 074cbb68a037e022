#!/usr/bin/env bash
# The README's test command: installs dependencies, configures, builds, runs every test.
# Exits non-zero on any failure.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/tools/install-deps.sh"
ORCHARD_WERROR=${ORCHARD_WERROR:-ON} "$root/tools/build.sh" -DORCHARD_WERROR="${ORCHARD_WERROR:-ON}"
cd "${ORCHARD_BUILD_DIR:-$root/build}"
ctest --output-on-failure -j "${JOBS:-$(nproc)}" --timeout 600
