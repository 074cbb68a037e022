#!/usr/bin/env bash
# orchard-mapper online on one core, fed LIDAR_POINTS at the sensor's 10 Hz: a small-world
# drive's LCM log replayed in real time by lcm-logplayer (on another core), the mapper pinned
# with taskset. Prints the frames sent / processed / dropped, the sweep thread's wall time per
# frame (p50, p99, max), the arrival-to-pose lag, and the margin left of the 100 ms budget at
# p99, with the machine's load beside them (figures, not a test).
#
#   mapping/bench/online_bench.sh [--build DIR] [--work DIR] [--seed 11] [--cpu 0]
#                                 [--player-cpu 1] [--port 7791] [--set key=value ...]
#
# The world is `orchard-vineyard --small --seed S` (made once, kept in WORK). --cpu "" runs the
# mapper unpinned.
set -euo pipefail
here="$(cd "$(dirname "$0")/../.." && pwd)"
build="$here/build"
work=""
seed=11
cpu=0
player_cpu=1
port=7791
sets=()
source "$here/mapping/bench/bench_common.sh"
while [[ $# -gt 0 ]]; do
  case "$1" in
    --seed) seed="$2"; shift 2 ;;
    --cpu) cpu="$2"; shift 2 ;;
    --player-cpu) player_cpu="$2"; shift 2 ;;
    --port) port="$2"; shift 2 ;;
    *) bench_option "$0" "$@"; shift "$bench_shift" ;;
  esac
done
work="${work:-$build/onlinebench}"
mapper="$build/mapping/app/orchard-mapper"
vineyard="$build/tools/vineyard/orchard-vineyard"
bench_need "$mapper" "$vineyard"
command -v lcm-logplayer > /dev/null || { echo "lcm-logplayer not found (liblcm-bin)" >&2; exit 1; }
mkdir -p "$work"
world="$work/world_seed$seed"
if [[ ! -f "$world/drive.lcmlog" ]]; then
  nice -n 5 "$vineyard" --small --seed "$seed" --no-kitti -j 1 -o "$world" --force > "$work/gen.log" 2>&1 ||
    { echo "world generation failed (see $work/gen.log)" >&2; exit 1; }
fi
sent=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['scans'])" "$world/summary.json")
url="udpm://239.255.76.67:$port?ttl=0&recv_buf_size=4194304"
pin=(); [[ -n "$cpu" ]] && pin=(taskset -c "$cpu")
ppin=(); [[ -n "$player_cpu" ]] && ppin=(taskset -c "$player_cpu")
log="$work/online_seed$seed.log"
duration=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['drive_duration_s'] + 8)" "$world/summary.json")

# The mapper first (listening), then the log in real time; the mapper stops after the drive.
"${pin[@]}" "$mapper" "${sets[@]}" online --lcm-url "$url" --insecure --duration "$duration" \
  --out "$work/out_seed$seed" > "$log" 2>&1 &
mapper_pid=$!
trap 'kill "$mapper_pid" 2> /dev/null || true' EXIT
sleep 2
load_before=$(cut -d' ' -f1-3 /proc/loadavg)
"${ppin[@]}" lcm-logplayer -l "$url" -e '^(LIDAR_POINTS|GNSS_FIX)$' "$world/drive.lcmlog" > /dev/null 2>&1
load_after=$(cut -d' ' -f1-3 /proc/loadavg)
wait "$mapper_pid" || { echo "orchard-mapper online failed (see $log)" >&2; exit 1; }
trap - EXIT

line=$(grep -o 'online: [0-9]* frames, .*grids' "$log" | tail -1)
times=$(grep -o 'frame wall ms p50 .*' "$log" | tail -1)
[[ -n "$line" && -n "$times" ]] || { echo "no summary in $log" >&2; exit 1; }
p99=$(sed -E 's/.*wall ms p50 [0-9.]+ p99 ([0-9.]+).*/\1/' <<< "$times")
echo "seed $seed, mapper on cpu '${cpu:-any}', player on cpu '${player_cpu:-any}', $sent sweeps sent at 10 Hz"
echo "$line"
read -r frames dropped bad < <(sed -E 's/online: ([0-9]+) frames, ([0-9]+) dropped, ([0-9]+) bad.*/\1 \2 \3/' <<< "$line")
echo "lost before the mapper (sent - processed - dropped - bad): $((sent - frames - dropped - bad))"
echo "$times"
awk -v p="$p99" 'BEGIN { printf "margin at p99: %.1f ms of the 100 ms frame budget\n", 100 - p }'
echo "load average before / after: $load_before / $load_after (nproc $(nproc))"
