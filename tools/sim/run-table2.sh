#!/usr/bin/env bash
# The paper's Table 2 cross-process: orchard-sim and orchard-controller as separate processes
# (pty NMEA, unix CAN, LCM on loopback), recorded by lcm-logger, scored by orchard-eval.
#   tools/sim/run-table2.sh BUILD_DIR OUT_DIR [rates (default "10 50")] [paths (default "comb smooth")]
# A path is "comb", "smooth" (the built-in two rows) or STYLE=FILE.csv (a planner path; the
# robot starts on its first sample).
set -euo pipefail
build=${1:?build dir}; out=${2:?output dir}
rates=${3:-10 50}; paths=${4:-comb smooth}
root=$(cd "$(dirname "$0")/../.." && pwd)
sim=$build/tools/sim/orchard-sim; ctl=$build/firmware_host/app/orchard-controller
drive=$build/tools/sim/orchard-sim-drive; eval=$build/tools/eval/orchard-eval
mkdir -p "$out"
# A key of this run's own (docs/operations.md, "Network model"): the controller verifies with
# it, orchard-sim-drive signs its path and requests.
key="$out/lcm.key"; rm -f "$key"
(umask 077 && od -An -tx1 -N32 /dev/urandom | tr -d ' \n' > "$key" && echo >> "$key")
port=$((7500 + $$ % 100))
url="udpm://239.255.76.67:${port}?ttl=0"
pids=()
cleanup() { for p in "${pids[@]:-}"; do [ -n "$p" ] && kill -TERM -- "-$p" 2>/dev/null || true; done; }
trap cleanup EXIT
for spec in $paths; do
  style=${spec%%=*}; file=""; start=()
  if [ "$spec" != "$style" ]; then
    file=${spec#*=}
    read -r sx sy syaw < <(awk -F, 'NR == 2 { print $2, $3, $4 * 180 / 3.141592653589793 }' "$file")
    start=(--start-x "$sx" --start-y "$sy" --start-yaw-deg "$syaw")
  fi
  for rate in $rates; do
    tag="${style}_${rate}hz${file:+_file}"; rtk=10; [ "$rate" -gt 10 ] && rtk=20
    echo "== $tag (controller ${rate} Hz, RTK ${rtk} Hz)"
    rm -f "$out/$tag.lcmlog" "$out/$tag.pty"
    setsid lcm-logger --lcm-url="$url" -f "$out/$tag.lcmlog" >/dev/null 2>&1 & pids+=($!)
    setsid "$sim" --config "$root/config/sim.yaml" --can "unix:$out/$tag.sock" --pty-link "$out/$tag.pty" \
      --lcm-url "$url" --set rtk.rate_hz="$rtk" --duration 400 --log-level warn "${start[@]}" >"$out/${tag}_sim.log" 2>&1 & pids+=($!)
    for _ in $(seq 100); do [ -s "$out/$tag.pty" ] && break; sleep 0.05; done
    setsid "$ctl" --config "$root/config/controller.yaml" --gnss-device "$(cat "$out/$tag.pty")" \
      --can "unix:$out/$tag.sock" --lcm-url "$url" --rate "$rate" --set loop.lock_memory=false \
      --set log_level=warn --key "$key" >"$out/${tag}_controller.log" 2>&1 & pids+=($!)
    "$drive" --path "${file:-$style}" --lcm-url "$url" --key "$key" || echo "   (drive exit $?)"
    sleep 1
    cleanup; pids=(); sleep 0.5
    "$eval" "$out/$tag.lcmlog" --style "$style" --plots "$out/$tag" \
      --label "$style path, control $rate Hz, RTK $rtk Hz, cross-process" | tee "$out/$tag.txt"
  done
done
