#!/usr/bin/env bash
# The README's main job: installs dependencies, builds, then runs the simulated orchard
# mission (tools/mission/orchard-mission). Extra arguments go to the mission.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/tools/install-deps.sh"
echo "run-mission: building (first build takes several minutes on 2 cores)"
"$root/tools/build.sh"
build=${ORCHARD_BUILD_DIR:-$root/build}
exec "$build/tools/mission/orchard-mission" --source "$root" --build "$build" "$@"
