#!/usr/bin/env bash
# Fuzzes every target for a set time under ASan + UBSan and reports executions and crashes.
#
#   tests/fuzz/run_fuzz.sh [-s SECONDS_PER_TARGET] [-b FUZZ_BUILD_DIR] [-d SHARED_DATA] [TARGET...]
#
# The fuzz build (clang-14, once):
#   CC=clang-14 CXX=clang++-14 cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
#       -DORCHARD_FUZZ=ON -DORCHARD_BUILD_BENCHMARKS=OFF
#   ninja -C build-fuzz fuzz_all
# Each target starts from the committed seeds (tests/fuzz/corpus/TARGET) plus seeds made from
# ../shared/data (make_seeds.py); new inputs go to BUILD/fuzz-work/TARGET/corpus, crashes to
# BUILD/fuzz-work/TARGET/crash-*. One line per target: executions, exec/s, coverage, crashes.
# Exit status: 1 when any target crashed (or did not run).
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
seconds=120
build="$root/build-fuzz"
shared="$root/../shared/data"
while getopts "s:b:d:h" opt; do
  case $opt in
    s) seconds=$OPTARG ;;
    b) build=$OPTARG ;;
    d) shared=$OPTARG ;;
    *) sed -n '2,13p' "$0"; exit 0 ;;
  esac
done
shift $((OPTIND - 1))
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(nmea agilex map_server field_yaml movingai kitti pcd ouster lcm_log config lcm_messages)

work="$build/fuzz-work"
mkdir -p "$work"
python3 "$here/make_seeds.py" --shared "$shared" --out "$work/derived" > /dev/null || true
# A hostile size must come back as bad_alloc (which the readers catch), not abort the fuzzer.
export ASAN_OPTIONS="allocator_may_return_null=1:max_allocation_size_mb=1024:detect_leaks=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"

status=0
printf "%-14s %12s %10s %8s %8s %8s\n" target executions exec_per_s cov features crashes
for t in "${targets[@]}"; do
  exe="$build/tests/fuzz/fuzz_$t"
  if [ ! -x "$exe" ]; then
    printf "%-14s (not built: %s)\n" "$t" "$exe"; status=1; continue
  fi
  dir="$work/$t"
  mkdir -p "$dir/corpus"
  seeds=()
  [ -d "$here/corpus/$t" ] && seeds+=("$here/corpus/$t")
  [ -d "$work/derived/$t" ] && seeds+=("$work/derived/$t")
  [ "$t" = config ] && seeds+=("$root/config")
  [ "$t" = nmea ] && [ -d "$shared/nmea" ] && seeds+=("$shared/nmea")
  case $t in  # inputs as large as a real one needs; larger only slows the search
    ouster) max_len=65536 ;; movingai|kitti) max_len=16384 ;; map_server) max_len=8192 ;; *) max_len=4096 ;;
  esac
  log="$dir/fuzz.log"
  (cd "$dir" && "$exe" -max_total_time="$seconds" -max_len=$max_len -rss_limit_mb=3072 \
      -malloc_limit_mb=2048 -timeout=20 -print_final_stats=1 -artifact_prefix="$dir/" \
      "$dir/corpus" "${seeds[@]}" > "$log" 2>&1)
  rc=$?
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
  cov=$(grep -o "cov: [0-9]*" "$log" | tail -1 | awk '{print $2}')
  ft=$(grep -o "ft: [0-9]*" "$log" | tail -1 | awk '{print $2}')
  crashes=$(ls "$dir" | grep -c -E '^(crash|leak|timeout|oom)-' || true)
  printf "%-14s %12s %10s %8s %8s %8s\n" "$t" "${execs:-?}" "${rate:-?}" "${cov:-?}" "${ft:-?}" "$crashes"
  if [ $rc -ne 0 ] || [ "$crashes" -gt 0 ]; then
    status=1
    grep -m3 -E "ERROR: |SUMMARY: |runtime error" "$log" | sed 's/^/    /'
  fi
done
exit $status
