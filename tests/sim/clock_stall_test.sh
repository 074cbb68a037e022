#!/usr/bin/env bash
# Lockstep simulated time, cross-process: orchard-sim --lockstep and orchard-controller
# --sim-clock run the clock forward together (the simulated clock outruns the wall); then the
# simulator is frozen (SIGSTOP) and the controller must fault "clock stalled" and exit on its
# own within its stall timeout, not hang. Also: --sim-clock is refused on a URL that could
# leave the host.
#   clock_stall_test.sh ORCHARD_SIM ORCHARD_CONTROLLER SOURCE_DIR
set -uo pipefail
sim=$1 controller=$2 src=$3
dir=$(mktemp -d /tmp/orchard_clock_stall.XXXXXX)
url="udpm://239.255.76.67:7961?ttl=0"
sim_pid="" ctl_pid=""
cleanup() {
  [ -n "$sim_pid" ] && { kill -CONT "$sim_pid"; kill -TERM "$sim_pid"; } 2>/dev/null
  [ -n "$ctl_pid" ] && kill -TERM "$ctl_pid" 2>/dev/null
  sleep 0.3
  [ -n "$sim_pid" ] && kill -KILL "$sim_pid" 2>/dev/null
  [ -n "$ctl_pid" ] && kill -KILL "$ctl_pid" 2>/dev/null
  rm -rf "$dir"
}
trap cleanup EXIT
fail() { echo "FAIL: $*"; echo "--- sim"; tail -n 20 "$dir/sim.log"; echo "--- controller"; tail -n 30 "$dir/controller.log"; exit 1; }

"$controller" --config "$src/config/controller.yaml" --lcm-url "udpm://239.255.76.67:7961?ttl=1" \
  --sim-clock --check-config > "$dir/refused.log" 2>&1
rc=$?
[ $rc -eq 2 ] || fail "--sim-clock on ttl=1 exited $rc, expected 2 (refused)"
grep -q "refused" "$dir/refused.log" || fail "no refusal message"

"$sim" --config "$src/config/sim.yaml" --can "unix:$dir/can.sock" --pty-link "$dir/pty" \
  --lcm-url "$url" --lockstep --lockstep-period 0.02 > "$dir/sim.log" 2>&1 &
sim_pid=$!
for _ in $(seq 100); do [ -s "$dir/pty" ] && break; sleep 0.1; done
[ -s "$dir/pty" ] || fail "the simulator wrote no pty link"
start=$(date +%s.%N)
"$controller" --config "$src/config/controller.yaml" --lcm-url "$url" --gnss-device "$(cat "$dir/pty")" \
  --can "unix:$dir/can.sock" --sim-clock --clock-stall-timeout 1.0 > "$dir/controller.log" 2>&1 &
ctl_pid=$!
sleep 4
kill -0 "$ctl_pid" 2>/dev/null || fail "the controller ended while the clock ran"
kill -STOP "$sim_pid"
frozen=$(date +%s.%N)
# The simulator's last status line tells how far simulated time ran in the wall time so far.
for _ in $(seq 100); do kill -0 "$ctl_pid" 2>/dev/null || break; sleep 0.1; done
kill -0 "$ctl_pid" 2>/dev/null && fail "the controller still runs 10 s after the clock stopped"
wait "$ctl_pid"
rc=$?
ctl_pid=""
ended=$(date +%s.%N)
[ $rc -eq 4 ] || fail "the controller exited $rc, expected 4 (clock stalled)"
grep -q "clock stalled" "$dir/controller.log" || fail "no 'clock stalled' in the controller log"
awk -v a="$frozen" -v b="$ended" 'BEGIN { exit !(b - a < 6.0) }' || fail "took more than 6 s to stop"
# Simulated time ran faster than the wall before the freeze: the controller's cycles count
# simulated periods (50 Hz).
cycles=$(grep -oE "stopped after [0-9]+ cycles" "$dir/controller.log" | grep -oE "[0-9]+")
[ -n "$cycles" ] || fail "no cycle count"
awk -v c="$cycles" -v a="$start" -v b="$frozen" 'BEGIN { sim = c / 50.0; wall = b - a;
  printf "simulated %.1f s in %.1f s wall (%.1fx)\n", sim, wall, sim / wall; exit !(sim > wall) }' \
  || fail "the simulated clock did not outrun the wall"
echo "clock stall: ok"
