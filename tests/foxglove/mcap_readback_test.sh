#!/usr/bin/env bash
# orchard-replay export-mcap on a fixture log, read back with the official mcap Python reader.
#   mcap_readback_test.sh WRITE_FIXTURE_LOG ORCHARD_REPLAY SOURCE_DIR BUILD_DIR
set -uo pipefail
fixture=$1 replay=$2 src=$3 build=$4
py=$("$src/tests/foxglove/python_venv.sh" "$build" mcap) || exit $?
out=$(mktemp -d /tmp/orchard_mcap_test.XXXXXX)
trap 'rm -rf "$out"' EXIT
"$fixture" "$out/run.lcmlog" || { echo "FAIL: fixture"; exit 1; }
for c in zstd lz4; do
  "$replay" export-mcap "$out/run.lcmlog" "$out/run-$c.mcap" --compression $c --chunk-size 65536 \
    || { echo "FAIL: export-mcap --compression $c exited $?"; exit 1; }
  [ ! -e "$out/run-$c.mcap.partial" ] || { echo "FAIL: partial file left behind"; exit 1; }
  echo "== $c: $(stat -c %s "$out/run-$c.mcap") bytes"
  "$py" "$src/tests/foxglove/mcap_readback.py" "$out/run.lcmlog" "$out/run-$c.mcap" || exit 1
done
