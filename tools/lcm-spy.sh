#!/usr/bin/env bash
# Starts lcm-spy with the orchard message jar on the CLASSPATH so every channel is decoded.
#   tools/lcm-spy.sh [--lcm-url URL]      (default udpm://239.255.76.67:7667?ttl=0)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
jar=""
for candidate in "${ORCHARD_LCM_JAR:-}" "$here/../build/lcm_types/orchard_lcm_types.jar" \
                 "$here/../share/orchard/java/orchard_lcm_types.jar" \
                 /usr/local/share/orchard/java/orchard_lcm_types.jar \
                 /usr/share/orchard/java/orchard_lcm_types.jar; do
  if [ -n "$candidate" ] && [ -f "$candidate" ]; then jar=$candidate; break; fi
done
if [ -z "$jar" ]; then
  echo "lcm-spy.sh: orchard_lcm_types.jar not found; build the project first (tools/build.sh)" >&2
  exit 1
fi
export CLASSPATH="$jar${CLASSPATH:+:$CLASSPATH}"
url="udpm://239.255.76.67:7667?ttl=0"
if [ $# -eq 0 ]; then set -- --lcm-url "$url"; fi
exec lcm-spy "$@"
