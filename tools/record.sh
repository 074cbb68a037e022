#!/usr/bin/env bash
# Records a run for orchard-replay: wraps lcm-logger with the channels the replay needs and a
# dated file name, and stops cleanly on Ctrl-C / SIGTERM (the log is flushed and complete).
#
#   tools/record.sh [-u LCM_URL] [-d DIR] [-n NAME] [-a] [-- extra lcm-logger args]
#     -u  LCM URL (default: $ORCHARD_LCM_URL or udpm://239.255.76.67:7667?ttl=0)
#     -d  output folder (default: ./logs)
#     -n  run name put in the file name (default: run)
#     -a  record every channel (LIDAR_POINTS too: large), not only the replay's
#   The file is DIR/orchard-NAME-YYYYmmdd-HHMMSS.lcm (UTC); its path is printed at the start.
#   Then: orchard-replay check|score|identify|tune FILE  (see tools/replay/README.md)
set -euo pipefail

url=${ORCHARD_LCM_URL:-"udpm://239.255.76.67:7667?ttl=0"}
dir=./logs
name=run
all=0
usage() { awk 'NR > 1 && /^#/ { sub(/^# ?/, ""); print; next } NR > 1 { exit }' "$0"; }
while getopts "u:d:n:ah" opt; do
  case $opt in
    u) url=$OPTARG ;;
    d) dir=$OPTARG ;;
    n) name=$OPTARG ;;
    a) all=1 ;;
    h) usage; exit 0 ;;
    *) usage >&2; exit 2 ;;
  esac
done
shift $((OPTIND - 1))
[[ ${1:-} == "--" ]] && shift

command -v lcm-logger >/dev/null || { echo "record.sh: lcm-logger not found (apt-get install liblcm-bin)" >&2; exit 1; }
[[ $name =~ ^[A-Za-z0-9._-]+$ ]] || { echo "record.sh: -n NAME may hold letters, digits, . _ - only" >&2; exit 2; }
mkdir -p "$dir"

# The channels orchard-replay reads (lcm_types/include/orchard_lcm/channels.hpp), plus the
# operator's requests and ROBOT_POSE for context.
channels='^(PATH|TRACKING|DRIVE_CMD|GNSS_FIX|CHASSIS_STATE|SIM_TRUTH|CONTROLLER_STATUS|ROBOT_POSE|CONTROL_REQUEST|PLANNER_STATUS)$'
[[ $all == 1 ]] && channels='.*'

stem="$dir/orchard-$name-$(date -u +%Y%m%d-%H%M%S)"
file="$stem.lcm"
n=1
while [[ -e $file ]]; do file="$stem-$n.lcm"; n=$((n + 1)); done  # never overwrite a log
echo "record.sh: recording $url to $file (Ctrl-C to stop)" >&2
echo "$file"
exec lcm-logger --lcm-url="$url" --channel="$channels" --quiet "$@" "$file"
