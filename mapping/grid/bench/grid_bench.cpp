// Grid building time: one OS1-64-sized keyframe (65,536 points) of a synthetic vineyard row
// scene fused into the MRPT grid, ours at 1440 and 360 ray bins, beside MRPT's own 2D laser
// insertion of the same scan's obstacle band (CObservation2DRangeScan, 1440 rays) as baseline.
#include <benchmark/benchmark.h>

#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/obs/CObservation2DRangeScan.h>

#include <cmath>
#include <numbers>
#include <random>

#include "mapping/grid/navigation_grid.hpp"

namespace {

using Cloud = std::vector<Eigen::Vector3f>;

/// 64 beams over +-16.6 deg, 1024 columns; ground at -1 m, vine rows (1.8 m tall walls) at
/// y = +-1.5 m, +-4.5 m ...
Cloud vineyard_scan() {
  Cloud c;
  std::mt19937 rng(1);
  std::normal_distribution<float> n(0.0f, 0.01f);
  for (int u = 0; u < 64; ++u) {
    const double alt = (16.6 - u * 33.2 / 63) * std::numbers::pi / 180;
    for (int v = 0; v < 1024; ++v) {
      const double az = v * 2 * std::numbers::pi / 1024;
      const Eigen::Vector3d d(std::cos(az) * std::cos(alt), std::sin(az) * std::cos(alt),
                              std::sin(alt));
      double r = 60.0;
      if (d.z() < 0) r = std::min(r, 1.0 / -d.z());
      if (std::abs(d.y()) > 1e-6) {
        const double row = d.y() > 0 ? 1.5 : -1.5;
        const double t = row / d.y();
        const double z = t * d.z();
        if (z > -1.0 && z < 0.8) r = std::min(r, t);
      }
      if (r < 50.0) c.emplace_back((d * r).cast<float>() + Eigen::Vector3f(n(rng), n(rng), n(rng)));
    }
  }
  return c;
}

void BM_OurGridKeyframe(benchmark::State& state) {
  const Cloud scan = vineyard_scan();
  orchard::mapping::grid::GridConfig cfg;
  cfg.ray_bins = static_cast<int>(state.range(0));
  for (auto _ : state) {
    orchard::mapping::grid::NavigationGridBuilder b(cfg);
    b.add_keyframe(Eigen::Isometry3d::Identity(), scan);
    benchmark::DoNotOptimize(b.stats().rays);
  }
  state.counters["points"] = static_cast<double>(scan.size());
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_OurGridKeyframe)->Arg(1440)->Arg(360)->Unit(benchmark::kMillisecond);

void BM_MrptLaserInsertion(benchmark::State& state) {
  const Cloud scan = vineyard_scan();
  mrpt::obs::CObservation2DRangeScan obs;
  const int bins = 1440;
  obs.aperture = static_cast<float>(2 * std::numbers::pi);
  obs.maxRange = 30.0f;
  obs.resizeScan(bins);
  std::vector<float> nearest(bins, 30.0f);
  for (const auto& p : scan) {
    if (p.z() < -0.8f || p.z() > 0.8f) continue;  // the 0.2-1.8 m band above the -1 m ground
    const double az = std::atan2(p.y(), p.x());
    const int k = std::clamp(static_cast<int>((az + std::numbers::pi) / (2 * std::numbers::pi) * bins), 0, bins - 1);
    nearest[static_cast<std::size_t>(k)] = std::min(nearest[static_cast<std::size_t>(k)], std::hypot(p.x(), p.y()));
  }
  for (int k = 0; k < bins; ++k) {
    obs.setScanRange(static_cast<std::size_t>(k), nearest[static_cast<std::size_t>(k)]);
    obs.setScanRangeValidity(static_cast<std::size_t>(k), nearest[static_cast<std::size_t>(k)] < 30.0f);
  }
  for (auto _ : state) {
    mrpt::maps::COccupancyGridMap2D m(-32, 32, -32, 32, 0.1f);
    m.insertObservation(obs);
    benchmark::DoNotOptimize(m.getCell(0, 0));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_MrptLaserInsertion)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
