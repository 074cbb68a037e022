#!/usr/bin/env bash
#   mission_e2e_test.sh ORCHARD_MISSION SOURCE_DIR BUILD_DIR JAVA_CLASSPATH
set -uo pipefail
mission=$1 src=$2 build=$3 classpath=${4:-}
. "$(dirname "$0")/mission_common.sh" e2e
fail() { echo "FAIL: $*"; exit 1; }

# Relaxed GNSS timeouts: the simulated receiver shares 2 cores with the whole mission here; the
# strict defaults are tested deterministically in the controller and closed-loop tests.
"$mission" --source "$src" --build "$build" --max-scans 250 --lanes 1 --out "$rep" \
  --controller-set safety.gnss_timeout_s=1.0 --controller-set safety.heading_timeout_s=1.0 \
  > "$out/mission.out" 2>&1
rc=$?
tail -n 60 "$out/mission.out"
[ $rc -eq 0 ] || fail "orchard-mission exited $rc"
[ -s "$rep/report.md" ] || fail "no report.md"
grep -q "Drive: FINISHED" "$rep/report.md" || fail "the drive did not finish"
[ -s "$rep/map.png" ] || fail "no map picture"
[ -s "$rep/tracking_lateral.png" ] || fail "no tracking plot"
for f in map.svg tracking_lateral.svg tracking_xy.svg; do [ -s "$rep/$f" ] || fail "no $f beside its PNG"; done
[ -s "$rep/mission.mcap" ] || fail "no mission.mcap"
head -c 8 "$rep/mission.mcap" | od -An -tx1 | grep -q "89 4d 43 41 50 30 0d 0a" || fail "mission.mcap lacks the MCAP magic"

# Tracking within bounds: overall max lateral deviation of the true position (orchard-eval).
overall_max=$(grep -E "^ *overall " "$rep/report.md" | head -1 | awk '{print $3}')
[ -n "$overall_max" ] || fail "no overall line in the report"
awk -v m="$overall_max" 'BEGIN { exit !(m < 0.25) }' || fail "overall max lateral deviation $overall_max m >= 0.25 m"
echo "overall max lateral deviation: $overall_max m"

# Every process of the mission ended (they were all started with paths under $out).
sleep 0.5
if pgrep -f "$out" > /dev/null; then
  pgrep -af "$out"
  fail "processes of the mission are still running"
fi

# lcm-spy's jar decodes every channel of both recorded logs.
if [ -n "$classpath" ] && command -v java > /dev/null; then
  java -cp "$classpath" orchard_tools.DecodeCheck log "$rep/work/mission.lcmlog" \
    GNSS_FIX ROBOT_POSE DRIVE_CMD TRACKING CONTROLLER_STATUS CHASSIS_STATE PATH_CHUNK \
    CONTROL_REQUEST PLAN_REQUEST PLANNER_STATUS SIM_TRUTH || fail "jar failed on the mission log"
  java -cp "$classpath" orchard_tools.DecodeCheck log "$rep/work/world/drive.lcmlog" \
    LIDAR_POINTS GNSS_FIX SIM_TRUTH || fail "jar failed on the mapping drive log"
fi
echo "mission end to end: ok"
