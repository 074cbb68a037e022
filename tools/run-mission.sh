#!/usr/bin/env bash
# The README's main job: installs dependencies, builds, then runs the simulated orchard
# mission (tools/mission/orchard-mission). Extra arguments go to the mission.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${ORCHARD_BUILD_DIR:-$root/build}
for a in "$@"; do
  if [ "$a" = "-h" ] || [ "$a" = "--help" ]; then
    # Help installs and builds nothing.
    echo "usage: tools/run-mission.sh [orchard-mission options]"
    echo "  Installs the Debian packages (tools/install-deps.sh), builds into \$ORCHARD_BUILD_DIR"
    echo "  (default build/) and runs the simulated mission; options go to orchard-mission."
    echo "  e.g. tools/run-mission.sh --paper-plot --whole-field --fast"
    if [ -x "$build/tools/mission/orchard-mission" ]; then
      echo
      exec "$build/tools/mission/orchard-mission" --help
    fi
    echo "  (orchard-mission's own options are listed here once it is built)"
    exit 0
  fi
done
"$root/tools/install-deps.sh"
echo "run-mission: building (first build takes several minutes on 2 cores)"
"$root/tools/build.sh"
exec "$build/tools/mission/orchard-mission" --source "$root" --build "$build" "$@"
