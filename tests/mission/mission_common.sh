# Sourced by the mission tests (". mission_common.sh TAG"): a work folder of the test's own in
# $out, whose processes are stopped and which is removed on exit, and the report folder $rep.
out=$(mktemp -d "/tmp/orchard_mission_$1.XXXXXX")
cleanup() {
  pkill -TERM -f "$out" 2>/dev/null
  sleep 0.5
  pkill -KILL -f "$out" 2>/dev/null
  rm -rf "$out"
}
trap cleanup EXIT
rep=$out/report  # the mission writes $rep.partial and renames it to $rep when complete
