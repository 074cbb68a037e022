#!/usr/bin/env bash
# The Java jar (what lcm-spy loads) decodes every message type a C++ program publishes.
#   java_decode_test.sh PUBLISHER CLASSPATH
set -euo pipefail
publisher=$1
classpath=$2
port=$(( 30000 + ($$ % 20000) ))
url="udpm://239.255.76.67:${port}?ttl=0"
java -cp "$classpath" orchard_tools.DecodeCheck listen "$url" 30 &
java_pid=$!
trap 'kill $java_pid $pub_pid 2>/dev/null || true' EXIT
sleep 1
"$publisher" "$url" 30 &
pub_pid=$!
wait $java_pid
rc=$?
kill $pub_pid 2>/dev/null || true
wait $pub_pid 2>/dev/null || true
exit $rc
