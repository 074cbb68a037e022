#!/usr/bin/env bash
# The README's test command: installs dependencies, configures, builds, runs every test.
# Exits non-zero on any failure.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
case "${1:-}" in
  -h|--help)
    echo "usage: tools/run-tests.sh"
    echo "  Installs the Debian packages (tools/install-deps.sh), builds into \$ORCHARD_BUILD_DIR"
    echo "  (default build/) and runs every test with ctest -j \$JOBS (default: the core count)."
    echo "  One test: cd build && ctest -R <regex> --output-on-failure"
    exit 0 ;;
esac
"$root/tools/install-deps.sh"
"$root/tools/build.sh"   # same settings as tools/run-mission.sh: no rebuild after it
cd "${ORCHARD_BUILD_DIR:-$root/build}"
ctest --output-on-failure -j "${JOBS:-$(nproc)}" --timeout 600
