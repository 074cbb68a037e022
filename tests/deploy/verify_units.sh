#!/usr/bin/env bash
# systemd-analyze verify on every unit; any complaint fails the test (it exits 0 on some
# warnings, so its output is checked too).
set -uo pipefail
analyze=$1
dir=$2
status=0
for unit in orchard-controller.service orchard-mapper.service orchard-planner.service \
            orchard-foxglove-bridge.service orchard.target; do
  [ -f "$dir/$unit" ] || { echo "missing $dir/$unit"; status=1; continue; }
  # User=orchard may not exist on the build machine; that is an install-time step.
  out=$(SYSTEMD_LOG_LEVEL=warning "$analyze" verify "$dir/$unit" 2>&1 | grep -v "Failed to resolve user\|User orchard\|unit configured to use User=orchard")
  rc=${PIPESTATUS[0]}
  if [ -n "$out" ]; then
    echo "$unit:"; echo "$out"; status=1
  else
    echo "$unit: ok"
  fi
done
# The controller unit carries the real-time settings the issue promises.
for key in Type=notify WatchdogSec= Restart=on-failure CPUSchedulingPolicy=fifo LimitRTPRIO= LimitMEMLOCK=infinity; do
  grep -q "^$key" "$dir/orchard-controller.service" || { echo "controller unit lacks $key"; status=1; }
done
# The robot runs on the monotonic clock only: no unit may select the simulator's clock.
for unit in "$dir"/*.service "$dir"/*.target; do
  if grep -nE -- "--sim-clock|--lockstep|SIM_CLOCK|--fast" "$unit"; then
    echo "$(basename "$unit") selects the simulated clock"; status=1
  fi
  # Signatures (docs/operations.md, "Network model"): no unit may opt out of them.
  if grep -nE -- "--insecure" "$unit"; then
    echo "$(basename "$unit") turns message signing off (--insecure)"; status=1
  fi
done
# The bridge is a network-facing viewer: no privileges, no writable system.
for key in NoNewPrivileges=yes ProtectSystem=strict CapabilityBoundingSet= RestrictAddressFamilies= SystemCallFilter=@system-service; do
  grep -q "^$key" "$dir/orchard-foxglove-bridge.service" || { echo "bridge unit lacks $key"; status=1; }
done
exit $status
