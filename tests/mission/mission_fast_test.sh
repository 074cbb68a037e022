#!/usr/bin/env bash
# The mission in lockstep simulated time (--fast) on the small world: it finishes, the
# controller ran on the simulator's clock, and the simulated clock ran faster than the wall.
#   mission_fast_test.sh ORCHARD_MISSION SOURCE_DIR BUILD_DIR
set -uo pipefail
mission=$1 src=$2 build=$3
. "$(dirname "$0")/mission_common.sh" fast
fail() { echo "FAIL: $*"; tail -n 40 "$out/mission.out"; exit 1; }

"$mission" --source "$src" --build "$build" --max-scans 250 --lanes 2 --out "$rep" --fast \
  > "$out/mission.out" 2>&1
rc=$?
tail -n 30 "$out/mission.out"
[ $rc -eq 0 ] || fail "orchard-mission --fast exited $rc"
grep -q "Drive: FINISHED" "$rep/report.md" || fail "the drive did not finish"
[ ! -e "$rep.partial" ] || fail "$rep.partial left behind after a complete mission"
grep -q "stamps on SIM_CLOCK" "$rep/work/logs/orchard-planner.log" || fail "the planner did not stamp on the simulated clock"
grep -q "SIM_CLOCK in lockstep" "$rep/work/logs/orchard-controller.log" || fail "the controller did not run on the simulated clock"
grep -q "lockstep simulated time" "$rep/work/logs/orchard-sim.log" || fail "the simulator did not run in lockstep"
# "in S s simulated, W s wall (R x real time; lockstep ...)"
line=$(grep -E "^- Drive: FINISHED" "$rep/report.md")
sim_s=$(echo "$line" | grep -oE "in [0-9.]+ s simulated" | grep -oE "[0-9.]+")
wall_s=$(echo "$line" | grep -oE "[0-9.]+ s wall" | grep -oE "[0-9.]+")
[ -n "$sim_s" ] && [ -n "$wall_s" ] || fail "no simulated/wall time in: $line"
echo "drive: $sim_s s simulated in $wall_s s wall"
awk -v s="$sim_s" -v w="$wall_s" 'BEGIN { exit !(s > w && s > 10) }' || fail "simulated $sim_s s did not outrun $wall_s s of wall time"
# START to FINISHED on the controller's own clock (its status stamps): simulated time, so it
# matches the drive's simulated seconds (SIM_TRUTH) and outruns the wall; no stall on the way.
ctl_line=$(grep -E "^- START to FINISHED on the controller's clock \(SIM_CLOCK\)" "$rep/report.md")
ctl_s=$(echo "$ctl_line" | grep -oE "\): [0-9.]+ s" | grep -oE "[0-9.]+")
[ -n "$ctl_s" ] || fail "no START to FINISHED time on SIM_CLOCK in: $ctl_line"
echo "START to FINISHED: $ctl_s s on the controller's clock; $(echo "$ctl_line" | grep -oE "START sent.*")"
awk -v c="$ctl_s" -v s="$sim_s" -v w="$wall_s" 'BEGIN { exit !(c > w && c <= s + 1 && c >= 0.8 * s) }' \
  || fail "START to FINISHED $ctl_s s on the controller's clock: not simulated time ($sim_s s simulated, $wall_s s wall)"
grep -q "clock stalled" "$rep/work/logs/orchard-controller.log" && fail "the controller's clock stalled"
overall_max=$(grep -E "^ *overall " "$rep/report.md" | head -1 | awk '{print $3}')
awk -v m="$overall_max" 'BEGIN { exit !(m < 0.25) }' || fail "overall max lateral deviation $overall_max m >= 0.25 m"
echo "mission --fast: ok"
