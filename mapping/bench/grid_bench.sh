#!/usr/bin/env bash
# The 2D grid against the vineyard's true grid on several seeds, with true poses (the grid
# builder alone) and with SLAM poses (builder + SLAM), one seed at a time, niced.
#
#   mapping/bench/grid_bench.sh [--build DIR] [--work DIR] [--seeds "5 11 23 31 47"]
#                               [--slam-seeds "11 23"] [--rtk-seeds ""] [--every 10]
#                               [--set key=value ...]
#
# Worlds are `orchard-vineyard --small --seed S` (made once, kept in WORK; with the LCM log for
# the --rtk-seeds). Pose sources: true (the KITTI folder's poses), slam (SLAM, LiDAR only, on the
# KITTI folder) and rtk (SLAM with the log's GNSS_FIX: seeded and georeferenced by RTK). Per seed
# and pose source it prints one line: IoU, IoU within one cell, precision, recall, cell recall of posts,
# trunks, wires, foliage and other, and the share of posts and trunks with an obstacle cell on
# them (orchard-grid-score, which rebuilds the world from its seed), with the CPU seconds of the
# mapper run. --set passes grid keys to orchard-mapper (e.g. --set grid.occlusion_fill_m=0).
# Figures, not tests: the machine may be shared, so CPU seconds are given beside wall.
set -euo pipefail
here="$(cd "$(dirname "$0")/../.." && pwd)"
build="$here/build"
work=""
seeds="5 11 23 31 47"
slam_seeds="11 23"
rtk_seeds=""
every=10
sets=()
source "$here/mapping/bench/bench_common.sh"
while [[ $# -gt 0 ]]; do
  case "$1" in
    --seeds) seeds="$2"; shift 2 ;;
    --slam-seeds) slam_seeds="$2"; shift 2 ;;
    --rtk-seeds) rtk_seeds="$2"; shift 2 ;;
    --every) every="$2"; shift 2 ;;
    *) bench_option "$0" "$@"; shift "$bench_shift" ;;
  esac
done
work="${work:-$build/gridbench}"
mapper="$build/mapping/app/orchard-mapper"
vineyard="$build/tools/vineyard/orchard-vineyard"
score="$build/tests/mapping/orchard-grid-score"
bench_need "$mapper" "$vineyard" "$score"
mkdir -p "$work"

# CPU seconds (user + sys) of a command, its output to a log.
cpu_of() {
  local log="$1"; shift
  /usr/bin/time -f "%U %S %e" -o "$log.time" nice -n 5 "$@" > "$log" 2>&1 ||
    { echo "FAILED: $* (see $log)" >&2; return 1; }
  awk '{printf "%.1f %.1f", $1 + $2, $3}' "$log.time"
}

printf "%-5s %-5s %s | %s\n" seed poses "scores (orchard-grid-score)" "mapper CPU s / wall s"
for seed in $seeds; do
  world="$work/world_seed$seed"
  rtk=0
  [[ " $rtk_seeds " == *" $seed "* ]] && rtk=1
  if [[ ! -d "$world" || ( $rtk == 1 && ! -f "$world/drive.lcmlog" ) ]]; then
    lcm=(--no-lcm)
    [[ $rtk == 1 ]] && lcm=()
    cpu_of "$work/gen_seed$seed.log" "$vineyard" --small --seed "$seed" "${lcm[@]}" -j 1 \
      -o "$world" --force > /dev/null
  fi
  truth="$world/grid/truth_grid.yaml"
  runs=(true)
  [[ " $slam_seeds " == *" $seed "* ]] && runs+=(slam)
  [[ $rtk == 1 ]] && runs+=(rtk)
  for poses in "${runs[@]}"; do
    out="$work/seed${seed}_$poses"
    rm -rf "$out"
    if [[ $poses == true ]]; then
      t=$(cpu_of "$out.log" "$mapper" "${sets[@]}" grid --kitti "$world/kitti" --every "$every" \
            --out "$out" --truth-grid "$truth")
    elif [[ $poses == slam ]]; then
      t=$(cpu_of "$out.log" "$mapper" "${sets[@]}" map --kitti "$world/kitti" --out "$out" \
            --truth-grid "$truth" -q)
    else
      t=$(cpu_of "$out.log" "$mapper" "${sets[@]}" map --lcm-log "$world/drive.lcmlog" \
            --out "$out" --truth-grid "$truth" -q)
    fi
    s=$("$score" --grid "$out/grid.yaml" --seed "$seed" --small --truth "$truth" \
          --json "$out/score.json")
    printf "%-5s %-5s %s | %s\n" "$seed" "$poses" "$s" "$t"
  done
done
