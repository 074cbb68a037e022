#!/usr/bin/env bash
# Fuzzes every target to a set number of executions under ASan + UBSan and reports, per target,
# executions, exec/s, crashes and the corpus it grew.
#
#   tests/fuzz/run_fuzz.sh [-n RUNS] [-s MAX_SECONDS_PER_TARGET] [-b FUZZ_BUILD_DIR]
#                          [-d SHARED_DATA] [TARGET...]
#
# -n RUNS   executions per target (libFuzzer -runs; default 1000000, the issue's bar)
# -s SECS   time cap per target (default 1200): a target that is too slow stops there and its
#           line shows the executions it did reach, marked "below RUNS"
# The fuzz build (clang-14, once):
#   CC=clang-14 CXX=clang++-14 cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
#       -DORCHARD_FUZZ=ON -DORCHARD_BUILD_BENCHMARKS=OFF
#   ninja -C build-fuzz fuzz_all
# Each target starts from the committed seeds (tests/fuzz/corpus/TARGET) plus seeds made from
# ../shared/data (make_seeds.py); new inputs go to BUILD/fuzz-work/TARGET/corpus, crashes to
# BUILD/fuzz-work/TARGET/crash-*. Run it niced (nice -n 10) on a shared machine; targets run one
# at a time, one process each.
# Exit status: 1 when any target crashed, did not run, or stayed below RUNS.
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
runs=1000000
seconds=1200
build="$root/build-fuzz"
shared="$root/../shared/data"
while getopts "n:s:b:d:h" opt; do
  case $opt in
    n) runs=$OPTARG ;;
    s) seconds=$OPTARG ;;
    b) build=$OPTARG ;;
    d) shared=$OPTARG ;;
    *) sed -n '2,19p' "$0"; exit 0 ;;
  esac
done
shift $((OPTIND - 1))
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(nmea agilex map_server field_yaml movingai kitti pcd ouster lcm_log config lcm_messages)

# The longest input worth trying per format: as large as a real input needs to reach every
# branch (a header, a few records), no larger; a larger limit only slows each execution.
max_len_for() {
  case $1 in
    agilex) echo 512 ;;          # 5..13-byte frames: ~40 frames
    nmea) echo 2048 ;;           # a few epochs of sentences (<= 82 bytes each)
    config) echo 2048 ;;         # the project's YAMLs are 1-2 kB
    field_yaml) echo 2048 ;;     # a field with a few rows
    kitti) echo 2048 ;;          # 128 points, or some poses / times lines
    pcd) echo 2048 ;;            # header (~200 bytes) and some points
    lcm_log) echo 4096 ;;        # several events
    lcm_messages) echo 4096 ;;   # one message with small arrays (sizes come from the header)
    map_server) echo 4096 ;;     # YAML + a PGM of ~60x60
    movingai) echo 4096 ;;       # a ~50x50 map and a few scenarios
    ouster) echo 16384 ;;        # metadata JSON + a pcap with one 16-column packet
    *) echo 4096 ;;
  esac
}

work="$build/fuzz-work"
mkdir -p "$work"
python3 "$here/make_seeds.py" --shared "$shared" --out "$work/derived" > /dev/null || true
# A hostile size must come back as bad_alloc (which the readers catch), not abort the fuzzer.
export ASAN_OPTIONS="allocator_may_return_null=1:max_allocation_size_mb=1024:detect_leaks=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"

status=0
printf "%-13s %10s %9s %8s %8s %7s %7s %6s %7s %s\n" target executions exec_per_s seconds \
  crashes corpus0 corpus new max_len cov
for t in "${targets[@]}"; do
  exe="$build/tests/fuzz/fuzz_$t"
  if [ ! -x "$exe" ]; then
    printf "%-13s (not built: %s)\n" "$t" "$exe"; status=1; continue
  fi
  dir="$work/$t"
  mkdir -p "$dir/corpus"
  seeds=()
  [ -d "$here/corpus/$t" ] && seeds+=("$here/corpus/$t")
  [ -d "$work/derived/$t" ] && seeds+=("$work/derived/$t")
  [ "$t" = config ] && seeds+=("$root/config")
  [ "$t" = nmea ] && [ -d "$shared/nmea" ] && seeds+=("$shared/nmea")
  max_len=$(max_len_for "$t")
  before=$(ls "$dir/corpus" | wc -l)
  log="$dir/fuzz.log"
  start=$(date +%s)
  touch "$dir/.started"
  (cd "$dir" && "$exe" -runs="$runs" -max_total_time="$seconds" -max_len="$max_len" \
      -rss_limit_mb=3072 -malloc_limit_mb=2048 -timeout=20 -print_final_stats=1 \
      -artifact_prefix="$dir/" "$dir/corpus" "${seeds[@]}" > "$log" 2>&1)
  rc=$?
  took=$(( $(date +%s) - start ))
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
  cov=$(grep -o "cov: [0-9]*" "$log" | tail -1 | awk '{print $2}')
  after=$(ls "$dir/corpus" | wc -l)
  # only what this run found (earlier runs' artifacts stay in the folder)
  crashes=$(find "$dir" -maxdepth 1 -newer "$dir/.started" -regextype egrep \
              -regex '.*/(crash|leak|timeout|oom|slow-unit)-.*' | wc -l)
  note=""
  if [ -n "$execs" ] && [ "$execs" -lt "$runs" ]; then note="  below $runs"; status=1; fi
  printf "%-13s %10s %9s %8s %8s %7s %7s %6s %7s %s%s\n" "$t" "${execs:-?}" "${rate:-?}" "$took" \
    "$crashes" "$before" "$after" "$((after - before))" "$max_len" "${cov:-?}" "$note"
  if [ $rc -ne 0 ] || [ "$crashes" -gt 0 ]; then
    status=1
    grep -m3 -E "ERROR: |SUMMARY: |runtime error" "$log" | sed 's/^/    /'
  fi
done
exit $status
