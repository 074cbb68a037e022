// Scans generated per second on the default (paper) world, and the acceleration grid's ray
// rate beside brute force over every primitive (the baseline).
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <random>

#include "common/ouster_metadata.hpp"
#include "tools/vineyard/lidar.hpp"

namespace orchard::vineyard {
namespace {

struct Fixture {
  World world = build_world(WorldConfig{});
  Scene scene{world};
  common::OusterMetadata meta = common::read_ouster_metadata(
      std::string(ORCHARD_TEST_DATA_DIR) + "/lidar/ouster/OS-1-64_sensor_config_reduced.json");
};
Fixture& fixture() {
  static Fixture f;  // built once per benchmark binary
  return f;
}

Eigen::Isometry3d lane_pose(double t) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(9.0, 40.0 + t, 1.0);
  return T;
}

void BM_ScanDefaultWorld(benchmark::State& state) {
  Fixture& f = fixture();
  LidarConfig c;
  c.threads = static_cast<int>(state.range(0));
  const OusterLidar lidar(f.meta, c);
  int64_t i = 0;
  std::size_t returns = 0;
  for (auto _ : state) {
    const Scan s = lidar.scan(f.scene, i, 0.1 * i, lane_pose);
    returns += s.returns();
    ++i;
  }
  state.counters["scans_per_s"] = benchmark::Counter(static_cast<double>(i), benchmark::Counter::kIsRate);
  state.counters["returns_per_scan"] = static_cast<double>(returns) / std::max<int64_t>(i, 1);
}
BENCHMARK(BM_ScanDefaultWorld)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// Cell size of the low grid [cm] against scan cost (one thread).
void BM_ScanLowCell(benchmark::State& state) {
  Fixture& f = fixture();
  SceneConfig sc;
  sc.low_cell_m = static_cast<float>(state.range(0)) / 100.0f;
  const Scene scene(f.world, sc);
  LidarConfig c;
  c.threads = 1;
  const OusterLidar lidar(f.meta, c);
  int64_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(lidar.scan(scene, i, 0.1 * i, lane_pose));
    ++i;
  }
  state.counters["scans_per_s"] = benchmark::Counter(static_cast<double>(i), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ScanLowCell)->Arg(50)->Arg(75)->Arg(100)->Arg(150)->Unit(benchmark::kMillisecond);

std::vector<std::pair<Eigen::Vector3f, Eigen::Vector3f>> rays(int n) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> a(-3.14f, 3.14f), e(-0.29f, 0.29f);
  std::vector<std::pair<Eigen::Vector3f, Eigen::Vector3f>> out;
  for (int i = 0; i < n; ++i) {
    const float az = a(rng), el = e(rng);
    out.push_back({Eigen::Vector3f(9, 40, 1),
                   Eigen::Vector3f(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az),
                                   std::sin(el))});
  }
  return out;
}

void BM_RaysGrid(benchmark::State& state) {
  Fixture& f = fixture();
  const auto rs = rays(1024);
  for (auto _ : state) {
    for (const auto& [o, d] : rs) benchmark::DoNotOptimize(f.scene.cast(o, d, 120.0f));
  }
  state.counters["rays_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations() * rs.size()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RaysGrid)->Unit(benchmark::kMillisecond);

void BM_RaysBruteForceBaseline(benchmark::State& state) {
  Fixture& f = fixture();
  const std::vector<Prim> prims = flatten(f.world);
  const auto rs = rays(64);
  for (auto _ : state) {
    for (const auto& [o, d] : rs) {
      float best = 120.0f, cosi = 0.0f;
      for (const Prim& p : prims) {
        const float t = intersect(p, o, d, 1e-4f, best, cosi);
        if (t > 0) best = t;
      }
      benchmark::DoNotOptimize(best);
    }
  }
  state.counters["rays_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations() * rs.size()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RaysBruteForceBaseline)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace orchard::vineyard

BENCHMARK_MAIN();
