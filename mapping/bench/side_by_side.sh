#!/usr/bin/env bash
# orchard-mapper beside KISS-ICP 1.3.0, in one run, on the same sweeps.
#
#   mapping/bench/side_by_side.sh [--build DIR] [--seeds "11 23 37"] [--data DIR] [--paper-plot]
#                                 [--mapper EXE] [--no-kiss]
#
# Installs kiss-icp==1.3.0 from PyPI into DIR/kiss-icp-venv (once), generates orchard-vineyard
# worlds, one per seed (--small: 8 rows x 30 m, 898 sweeps; --paper-plot: the paper's
# 132 x 144 m plot, ~2900 sweeps), and runs both on each world's KITTI-style sequence, then on the real KITTI 00 frames in DATA/lidar/kitti00. Prints whole-process CPU
# seconds, CPU ms per frame, frame time p50/p99, peak RSS and the trajectory error (rigid
# Umeyama alignment, LiDAR positions, vs the simulator's truth) and the ratio ours / KISS-ICP.
# orchard-mapper runs LiDAR-only here (the KITTI folders carry no GNSS). Figures, not tests.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
build="$root/build"
seeds="11 23 37"
data="$root/../shared/data"
world_flag="--small"
world_tag="small"
mapper_exe=""
no_kiss=0
while [[ $# -gt 0 ]]; do
  case "$1" in
    --build) build="$(cd "$2" && pwd)"; shift 2 ;;
    --seeds) seeds="$2"; shift 2 ;;
    --data) data="$2"; shift 2 ;;
    --paper-plot) world_flag=""; world_tag="paper"; shift ;;
    --mapper) mapper_exe="$2"; shift 2 ;;
    --no-kiss) no_kiss=1; shift ;;
    -h|--help) sed -n 2,14p "$0"; exit 0 ;;
    *) echo "side_by_side.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done

mapper="${mapper_exe:-$build/mapping/app/orchard-mapper}"
vineyard="$build/tools/vineyard/orchard-vineyard"
for exe in "$mapper" "$vineyard"; do
  [[ -x "$exe" ]] || { echo "missing $exe: ninja -C $build orchard-mapper orchard-vineyard" >&2; exit 1; }
done

venv="$build/kiss-icp-venv"
if [[ ! -x "$venv/bin/python" ]] || ! "$venv/bin/python" -c "import kiss_icp" 2>/dev/null; then
  echo "installing kiss-icp==1.3.0 into $venv" >&2
  python3 -m venv "$venv"
  "$venv/bin/pip" install -q "kiss-icp==1.3.0"
fi

work="$build/side_by_side"
mkdir -p "$work"

# Whole-process CPU (user + sys) and peak RSS of a command: "cpu_s rss_mb".
measure() {
  local log="$1"; shift
  /usr/bin/time -f "%U %S %M" -o "$log.time" "$@" > "$log" 2> "$log.err" || {
    echo "FAILED: $* (see $log.err)" >&2; tail -5 "$log.err" >&2; return 1; }
  awk '{printf "%.2f %.0f\n", $1 + $2, $3 / 1024}' "$log.time"
}

jget() { python3 -c "import json,sys; d=json.load(open(sys.argv[1])); v=d
for k in sys.argv[2].split('.'):
    v = v.get(k) if isinstance(v, dict) else None
print('nan' if v is None else v)" "$1" "$2"; }

printf "%-16s %-14s %6s %8s %9s %8s %8s %7s %8s %8s\n" \
  case system frames cpu_s ms/frame p50_ms p99_ms rss_mb ate_m grid_iou
row() { printf "%-16s %-14s %6s %8.2f %9.1f %8.1f %8.1f %7s %8s %8s\n" "$@"; }
ratios=()
grids=()

run_case() {
  local name="$1" seq="$2" kiss_flags="$3"
  local out="$work/$name"
  rm -rf "$out/mapper"
  local truth_grid=()
  [[ -f "$seq/../grid/truth_grid.yaml" ]] && truth_grid=(--truth-grid "$seq/../grid/truth_grid.yaml")
  read -r m_cpu m_rss < <(measure "$out.mapper.log" "$mapper" map --kitti "$seq" --out "$out/mapper" -q "${truth_grid[@]}")
  local s="$out/mapper/summary.json"
  local frames; frames="$(jget "$s" frames)"
  local m_ate; m_ate="$(jget "$s" trajectory_error.rmse_aligned_m)"
  row "$name" orchard-mapper "$frames" "$m_cpu" "$(echo "$m_cpu * 1000 / $frames" | bc -l)" \
    "$(jget "$s" frame_time_ms.p50)" "$(jget "$s" frame_time_ms.p99)" "$m_rss" \
    "$(printf %.3f "$m_ate" 2>/dev/null || echo -)" \
    "$(printf %.3f "$(jget "$s" grid.truth.obstacle_iou)" 2>/dev/null || echo -)"
  if [[ ${#truth_grid[@]} -gt 0 ]]; then
    # The grid builder judged apart from SLAM: the same grid from the true poses (every 10th
    # sweep, about the keyframe spacing).
    "$mapper" grid --kitti "$seq" --every 10 --out "$out/grid_true_poses" "${truth_grid[@]}" \
      > "$out.grid.log" 2>&1 || echo "grid with true poses FAILED (see $out.grid.log)" >&2
    local g="$out/grid_true_poses/grid_summary.json"
    grids+=("$(printf "%-16s grid IoU %.3f recall %.3f (SLAM poses) | %.3f recall %.3f (true poses)" \
      "$name" "$(jget "$s" grid.truth.obstacle_iou)" "$(jget "$s" grid.truth.recall)" \
      "$(jget "$g" truth.obstacle_iou)" "$(jget "$g" truth.recall)")")
  fi
  [[ $no_kiss == 1 ]] && return 0
  read -r k_cpu k_rss < <(measure "$out.kiss.log" "$venv/bin/python" "$here/kiss_icp_run.py" "$seq" $kiss_flags)
  local k="$out.kiss.log"
  local k_ate; k_ate="$(python3 -c "import json,sys; d=json.load(open(sys.argv[1]))
v=[d[x] for x in ('ate_m','ate_end_convention_m') if x in d]; print(min(v) if v else 'nan')" "$k")"
  row "$name" kiss-icp-1.3.0 "$(jget "$k" frames)" "$k_cpu" "$(echo "$k_cpu * 1000 / $frames" | bc -l)" \
    "$(jget "$k" frame_wall_ms_p50)" "$(jget "$k" frame_wall_ms_p99)" "$k_rss" \
    "$(printf %.3f "$k_ate" 2>/dev/null || echo -)" -
  ratios+=("$(printf "%-16s cpu ours/kiss %.2f   ate ours/kiss %s" "$name" \
    "$(echo "$m_cpu / $k_cpu" | bc -l)" \
    "$(python3 -c "import sys,math; a,b=float(sys.argv[1]),float(sys.argv[2]); print('-' if math.isnan(a) or math.isnan(b) else f'{a/b:.2f}')" "$m_ate" "$k_ate")")")
}

for seed in $seeds; do
  world="$work/vineyard_${world_tag}_seed$seed"
  if [[ ! -f "$world/kitti/poses.txt" ]]; then
    echo "generating vineyard seed $seed ($world)" >&2
    "$vineyard" $world_flag --seed "$seed" --no-lcm -o "$world" --force > "$world.gen.log" 2>&1
  fi
  run_case "${world_tag}_s$seed" "$world/kitti" "--max-range 100"
done

kitti="$data/lidar/kitti00"
if [[ -d "$kitti" ]]; then
  run_case "kitti00" "$kitti" "--max-range 100 --kitti-correct"
else
  echo "no $kitti: KITTI skipped" >&2
fi

echo
[[ ${#ratios[@]} -gt 0 ]] && printf "%s\n" "${ratios[@]}"
[[ ${#grids[@]} -gt 0 ]] && printf "%s\n" "${grids[@]}"
echo "cpu_s: whole process user+sys (both programs read the same .bin files); ms/frame = cpu_s / frames;"
echo "p50/p99: per-frame wall time inside each program; ate_m: RMSE after rigid alignment vs truth"
echo "(KISS-ICP scored with both the sweep-start and sweep-end pose convention, the better kept)."
