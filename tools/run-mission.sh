#!/usr/bin/env bash
# The README's main job: installs dependencies, builds, then runs the simulated orchard
# mission (tools/mission/orchard-mission). Extra arguments go to the mission.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/tools/install-deps.sh"
"$root/tools/build.sh" >/dev/null
build=${ORCHARD_BUILD_DIR:-$root/build}
if [ -x "$root/tools/mission/orchard-mission" ]; then
  exec "$root/tools/mission/orchard-mission" --build "$build" "$@"
fi
echo "run-mission: the mission runner is not built yet; showing the LCM message set instead" >&2
exec "$build/lcm_types/tests/orchard_lcm_publish_samples" "memq://" 1
