// Replay benchmarks on a recorded 10-minute run (controller core + simulator plant, all the
// channels orchard-controller and orchard-sim publish):
//  - events/s: our event-log parser beside LCM's own lcm::LogFile reader (the baseline), and
//    the decode into a RunLog;
//  - plant identification of the whole run;
//  - a sweep of 100 gain sets by closed-loop re-simulation, on 1 thread (baseline) and 2.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <lcm/lcm-cpp.hpp>
#include <thread>

#include "tools/replay/identify.hpp"
#include "common/atomic_file.hpp"
#include "tools/replay/lcm_decode.hpp"
#include "tools/replay/sweep.hpp"
#include "tools/replay/tests/synthetic_run.hpp"
#include "tools/sim/test_paths.hpp"

namespace {

using namespace orchard;

/// Two 290 m rows and a U-turn: about 600 m, 10 minutes at 1 m/s.
const common::Path& ten_minute_path() {
  static const common::Path path = [] {
    sim::TwoRowConfig c;
    c.row_length_m = 290.0;
    return sim::make_smooth_path(c);
  }();
  return path;
}

replay::ResimConfig bench_config() {
  replay::ResimConfig c;
  c.rate_hz = 50.0;
  c.noise_seeds = 1;
  return c;
}

struct Recorded {
  std::string file;
  std::size_t events = 0;
  double duration_s = 0.0;
};

const Recorded& recorded() {
  static const Recorded r = [] {
    const replay::GainSet gains{};
    const auto run =
        replay::testing::record_synthetic_run(ten_minute_path(), gains, bench_config(), 1);
    Recorded out;
    out.file = (std::filesystem::temp_directory_path() / "orchard_replay_bench.lcm").string();
    common::write_file_atomically(out.file, run.log_bytes);
    const replay::EventLog log = replay::parse_event_log(run.log_bytes);
    out.events = log.events.size();
    out.duration_s = run.live.time_s;
    return out;
  }();
  return r;
}

benchmark::Counter rate(double per_iteration, const benchmark::State& state) {
  return benchmark::Counter(per_iteration * static_cast<double>(state.iterations()),
                            benchmark::Counter::kIsRate);
}

void BM_ReadEventLog_Ours(benchmark::State& state) {
  const Recorded& r = recorded();
  for (auto _ : state) {
    const replay::EventLog log = replay::read_event_log(r.file);
    benchmark::DoNotOptimize(log.events.data());
  }
  state.counters["events/s"] = rate(static_cast<double>(r.events), state);
  state.counters["x_real_time"] = rate(r.duration_s, state);
}
BENCHMARK(BM_ReadEventLog_Ours)->Unit(benchmark::kMillisecond);

void BM_ReadEventLog_LcmLogFile(benchmark::State& state) {
  const Recorded& r = recorded();
  for (auto _ : state) {
    lcm::LogFile log(r.file, "r");
    std::size_t n = 0;
    while (const lcm::LogEvent* ev = log.readNextEvent()) {
      benchmark::DoNotOptimize(ev->data);
      ++n;
    }
    if (n != r.events) state.SkipWithError("lcm::LogFile read a different number of events");
  }
  state.counters["events/s"] = rate(static_cast<double>(r.events), state);
}
BENCHMARK(BM_ReadEventLog_LcmLogFile)->Unit(benchmark::kMillisecond);

void BM_ReadAndDecodeRun(benchmark::State& state) {
  const Recorded& r = recorded();
  for (auto _ : state) {
    const replay::RunLog run = replay::decode_run(replay::read_event_log(r.file));
    benchmark::DoNotOptimize(run.drive.data());
  }
  state.counters["events/s"] = rate(static_cast<double>(r.events), state);
  state.counters["x_real_time"] = rate(r.duration_s, state);
}
BENCHMARK(BM_ReadAndDecodeRun)->Unit(benchmark::kMillisecond);

void BM_IdentifyPlant(benchmark::State& state) {
  const replay::RunLog run = replay::decode_run(replay::read_event_log(recorded().file));
  for (auto _ : state) {
    const replay::PlantIdentification id = replay::identify_plant(run, {});
    benchmark::DoNotOptimize(id.speed.lag_s);
  }
}
BENCHMARK(BM_IdentifyPlant)->Unit(benchmark::kMillisecond)->Iterations(1);

/// 100 gain sets (5 Ld0 x 5 Kv x 4 Ki) on the 10-minute path.
void BM_Sweep100(benchmark::State& state) {
  replay::SweepGrid grid;
  grid.lookahead_base_m = {0.6, 0.8, 1.0, 1.3, 1.6};
  grid.lookahead_gain_s = {0.2, 0.5, 0.8, 1.1, 1.5};
  grid.integral_gain = {0.0, 0.25, 0.5, 1.0};
  const auto points = replay::grid_points(grid);
  const common::Path& path = ten_minute_path();
  const common::Se2 start{path[0].x_m, path[0].y_m, path[0].yaw_rad};
  replay::ResimConfig c = bench_config();
  c.noise_seeds = static_cast<int>(state.range(1));
  for (auto _ : state) {
    const auto results = replay::evaluate_parallel(path, start, points, c,
                                                   static_cast<unsigned>(state.range(0)));
    benchmark::DoNotOptimize(results.data());
  }
  state.counters["gain_sets"] = static_cast<double>(points.size());
  state.counters["threads"] = static_cast<double>(state.range(0));
  state.counters["noise_seeds"] = static_cast<double>(state.range(1));
}
BENCHMARK(BM_Sweep100)
    ->Args({1, 1})
    ->Args({2, 1})
    ->Args({2, 2})
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
