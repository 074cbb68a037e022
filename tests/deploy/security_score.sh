#!/usr/bin/env bash
# systemd-analyze security --offline on every service unit: the exposure score must be at most
# MAX (default 4.0, systemd's "OK"). Prints each unit's score; skips (exit 77) when this
# systemd-analyze has no --offline (systemd < 250).
#   security_score.sh SYSTEMD_ANALYZE UNIT_DIR [MAX]
set -uo pipefail
analyze=$1 dir=$2 max=${3:-4.0}
if ! "$analyze" security --help 2>&1 | grep -q -- "--offline"; then
  echo "SKIP: $analyze has no --offline"; exit 77
fi
status=0
for unit in orchard-controller.service orchard-mapper.service orchard-planner.service \
            orchard-foxglove-bridge.service; do
  [ -f "$dir/$unit" ] || { echo "missing $dir/$unit"; status=1; continue; }
  out=$(cd "$dir" && SYSTEMD_LOG_LEVEL=err "$analyze" security --offline=yes --no-pager "$unit" 2>&1)
  score=$(printf '%s\n' "$out" | sed -n 's/.*Overall exposure level for [^:]*: \([0-9.]*\).*/\1/p' | tail -1)
  if [ -z "$score" ]; then
    echo "$unit: no score in the output:"; printf '%s\n' "$out" | tail -5; status=1; continue
  fi
  if awk -v s="$score" -v m="$max" 'BEGIN { exit !(s <= m) }'; then
    echo "$unit: exposure $score (<= $max)"
  else
    echo "$unit: exposure $score > $max; the worst items:"
    printf '%s\n' "$out" | grep "✗" | sort -t' ' -k1 | head -15
    status=1
  fi
done
exit $status
