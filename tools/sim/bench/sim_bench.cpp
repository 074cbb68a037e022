// How fast the simulation runs: one simulated second of the plant (500 substeps with slip,
// lag, delay and roughness) beside a bare unicycle integration of the same steps (the floor),
// a second of the whole SimWorld (plant + chassis + RTK + NMEA), and a full in-process
// closed-loop run of the paper's smooth two-row path against its real duration.
#include <benchmark/benchmark.h>

#include <cmath>

#include "tools/sim/closed_loop.hpp"
#include "tools/sim/sim_world.hpp"
#include "tools/sim/test_paths.hpp"

namespace {

void BM_UnicycleBaseline(benchmark::State& state) {
  double x = 0, y = 0, yaw = 0;
  for (auto _ : state) {
    for (int i = 0; i < 500; ++i) {
      const double yaw_mid = yaw + 0.5 * 0.3 * 0.002;
      x += std::cos(yaw_mid) * 0.002;
      y += std::sin(yaw_mid) * 0.002;
      yaw += 0.3 * 0.002;
    }
    benchmark::DoNotOptimize(x);
    benchmark::DoNotOptimize(y);
  }
  state.SetLabel("500 steps = 1 simulated s");
}
BENCHMARK(BM_UnicycleBaseline);

void BM_VehiclePlantOneSecond(benchmark::State& state) {
  orchard::sim::VehiclePlant plant(orchard::sim::VehiclePlantConfig{});
  for (auto _ : state) {
    for (int i = 0; i < 50; ++i) {  // commands at 50 Hz, 2 ms substeps
      plant.command(1.0, 0.3);
      plant.step(0.02);
    }
    benchmark::DoNotOptimize(plant.state().pose.x_m);
  }
  state.SetLabel("500 substeps = 1 simulated s");
}
BENCHMARK(BM_VehiclePlantOneSecond);

void BM_SimWorldOneSecond(benchmark::State& state) {
  orchard::sim::SimConfig cfg;
  cfg.utc_start_us = 1'765'540'800'000'000;
  orchard::sim::SimWorld world(cfg);
  std::size_t bytes = 0;
  for (auto _ : state) {
    for (int i = 0; i < 500; ++i) bytes += world.step(0.002).serial_bytes.size();
  }
  benchmark::DoNotOptimize(bytes);
  state.SetLabel("plant + chassis + RTK + NMEA, 1 simulated s");
}
BENCHMARK(BM_SimWorldOneSecond);

void BM_ClosedLoopSmoothTwoRows(benchmark::State& state) {
  const orchard::common::Path path = orchard::sim::make_smooth_path({});
  orchard::sim::ClosedLoopConfig cfg;
  cfg.control_rate_hz = static_cast<double>(state.range(0));
  cfg.controller.antenna = orchard::sim::antenna_for(cfg.sim.rtk);
  double simulated_s = 0.0;
  for (auto _ : state) simulated_s = orchard::sim::run_closed_loop(cfg, path).end_t_s;
  state.counters["simulated_s"] = simulated_s;
  state.counters["x_real_time"] = benchmark::Counter(
      simulated_s * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ClosedLoopSmoothTwoRows)->Arg(10)->Arg(50)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
