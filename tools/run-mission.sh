#!/usr/bin/env bash
# The README's main job: installs dependencies, builds, then runs the simulated orchard
# mission (tools/mission/orchard-mission). Extra arguments go to the mission.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/tools/install-deps.sh"
"$root/tools/build.sh" >/dev/null
build=${ORCHARD_BUILD_DIR:-$root/build}
if [ -x "$build/tools/mission/orchard-mission" ]; then
  exec "$build/tools/mission/orchard-mission" --source "$root" --build "$build" "$@"
fi
echo "run-mission: the mission runner is not built yet; showing the LCM message set instead" >&2
exec "$build/lcm_types/tests/orchard_lcm_publish_samples" "memq://" 1
