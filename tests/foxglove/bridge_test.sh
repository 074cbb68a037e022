#!/usr/bin/env bash
# orchard-foxglove-bridge end to end: the fixture log played on a private LCM URL, a stdlib
# Python WebSocket client subscribing and decoding, and lcm-logger checking that the bridge
# published nothing on LCM. Loopback only, a free TCP port, its own LCM port (7871).
#   bridge_test.sh WRITE_FIXTURE_LOG BRIDGE SOURCE_DIR
set -uo pipefail
fixture=$1 bridge=$2 src=$3
url="udpm://239.255.76.67:7871?ttl=0"
out=$(mktemp -d /tmp/orchard_bridge_test.XXXXXX)
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null; done
  wait 2>/dev/null
  rm -rf "$out"
}
trap cleanup EXIT
fail() { echo "FAIL: $*"; [ -f "$out/bridge.log" ] && tail -20 "$out/bridge.log"; exit 1; }

"$fixture" "$out/run.lcmlog" > /dev/null || fail "fixture"
port=$(python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1",0)); print(s.getsockname()[1])')
"$bridge" --help | grep -q "Subscribe-only" || fail "--help"
"$bridge" --address 127.0.0.1 --port "$port" --lcm-url "$url" > "$out/bridge.log" 2>&1 &
pids+=($!)
bridge_pid=$!
for _ in $(seq 50); do
  grep -q "listening on" "$out/bridge.log" && break
  kill -0 "$bridge_pid" 2>/dev/null || fail "bridge exited"
  sleep 0.1
done
grep -q "listening on ws://127.0.0.1:$port" "$out/bridge.log" || fail "bridge not listening"

# Bound to loopback only: another address of this host refuses the connection.
other=$(hostname -I 2>/dev/null | awk '{print $1}')
if [ -n "$other" ] && [ "$other" != "127.0.0.1" ]; then
  if python3 -c "import socket,sys; socket.create_connection(('$other', $port), timeout=2)" 2>/dev/null; then
    fail "bridge bound to 127.0.0.1 accepted a connection on $other"
  fi
  echo "not reachable on $other: ok"
fi

/usr/bin/lcm-logger -q --lcm-url="$url" "$out/seen.lcmlog" > /dev/null 2>&1 &
pids+=($!)
logger_pid=$!
sleep 0.5
python3 "$src/tests/foxglove/bridge_client.py" 127.0.0.1 "$port" 100 -- \
  /usr/bin/lcm-logplayer -s 20 --lcm-url="$url" "$out/run.lcmlog" || fail "client"
sleep 0.5
kill -INT "$logger_pid"; wait "$logger_pid" 2>/dev/null

# Everything on LCM during the test came from the player: same channels, no more messages.
python3 - "$out/run.lcmlog" "$out/seen.lcmlog" <<'PY' || fail "the bridge published on LCM"
import collections, struct, sys
def channels(path):
    data, pos, c = open(path, "rb").read(), 0, collections.Counter()
    while pos + 28 <= len(data):
        _, _, _, cl, dl = struct.unpack_from(">IqqII", data, pos)
        c[data[pos + 28:pos + 28 + cl].decode()] += 1
        pos += 28 + cl + dl
    return c
played, seen = channels(sys.argv[1]), channels(sys.argv[2])
extra = {k: v for k, v in seen.items() if v > played.get(k, 0)}
print("LCM during the test:", sum(seen.values()), "messages; played", sum(played.values()))
sys.exit(1 if extra else 0)
PY
kill -TERM "$bridge_pid"; wait "$bridge_pid"; rc=$?
[ $rc -eq 0 ] || fail "bridge exited $rc on SIGTERM"
echo "bridge test: ok"
