# The options and checks the mapping benches share (sourced by grid_bench.sh, online_bench.sh).
#
#   bench_option SCRIPT "$@"  takes --build DIR, --work DIR or --set key=value (repeatable) into
#                             build, work and sets, setting bench_shift to the words it took;
#                             -h/--help prints SCRIPT's header comment; anything else is an
#                             error naming the argument.
#   bench_need EXE...         fails naming the first EXE that is not built, with the command
#                             that builds them.

bench_option() {
  local script="$1"
  shift
  case "$1" in
    --build) build="$2"; bench_shift=2 ;;
    --work) work="$2"; bench_shift=2 ;;
    --set) sets+=(--set "$2"); bench_shift=2 ;;
    -h|--help) awk 'NR > 1 && /^#/ { sub(/^# ?/, ""); print; next } NR > 1 { exit }' "$script"; exit 0 ;;
    *) echo "unknown argument $1 (see --help)" >&2; exit 2 ;;
  esac
}

bench_need() {
  local exe targets=""
  for exe in "$@"; do targets+=" $(basename "$exe")"; done
  for exe in "$@"; do
    [[ -x "$exe" ]] || { echo "missing $exe: cmake --build $build --target$targets" >&2; exit 1; }
  done
}
