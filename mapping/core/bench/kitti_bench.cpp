// Per-frame times of the SLAM pipeline on the real KITTI 00 frames 0-5 (HDL-64E, ~120k points)
// and on synthetic OS1-64 vineyard scans (64 x 1024), one core: odometry alone (projection,
// segmentation, features, scan-to-scan) against the whole pipeline, plain vs improved.
#include "mapping/core/slam_pipeline.hpp"
#include "mapping/core/testing/synthetic_scene.hpp"
#include "mapping/core/testing/real_data.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <ctime>

namespace om = orchard::mapping;

namespace {

struct Times {
  std::vector<double> odom, total, mapping, cpu;
};

double thread_cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

double pct(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(p * static_cast<double>(v.size() - 1))];
}

Times run(const std::vector<om::Scan>& scans, om::SlamConfig cfg, int repeats) {
  Times t;
  for (int r = 0; r < repeats; ++r) {
    const orchard::common::SteadyClock clock;
    om::SlamPipeline slam(cfg, clock);
    for (const auto& s : scans) {
      const double c0 = thread_cpu_ms();
      const om::FrameReport f = slam.process(s);
      const double cpu = thread_cpu_ms() - c0;
      if (f.frame == 0) continue;  // the first frame has nothing to match
      t.odom.push_back(f.odometry_ms);
      t.total.push_back(f.total_ms);
      t.mapping.push_back(f.mapping_ms);
      t.cpu.push_back(cpu);
    }
  }
  return t;
}

void print(const char* data, const char* setup, const Times& t) {
  std::printf("%-18s %-22s odometry p50 %6.1f ms | whole p50 %6.1f p99 %6.1f ms wall, "
              "%6.1f ms cpu | ndt-icp p50 %6.1f ms\n",
              data, setup, pct(t.odom, 0.5), pct(t.total, 0.5), pct(t.total, 0.99),
              pct(t.cpu, 0.5), pct(t.mapping, 0.5));
}

std::vector<om::Scan> synthetic_os1(int frames) {
  const om::SensorModel sensor = om::SensorModel::os1_64(1024);
  const auto scene = om::testing::vineyard_scene(8, 60.0);
  std::vector<om::Scan> scans;
  for (int k = 0; k < frames; ++k) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation() = Eigen::Vector3d(2.0 + 0.1 * k, 1.5, 1.0);  // 1 m/s between rows 0 and 1
    scans.push_back(om::testing::simulate_scan(scene, sensor, T, 0.1 * k, 0.01, 100 + k,
                                               Eigen::Vector3d(1.0, 0, 0)));
  }
  return scans;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"SLAM per-frame timing on KITTI 00 frames 0-5 and synthetic OS1-64 scans"};
  int repeats = 3, synth_frames = 30;
  app.add_option("--repeats", repeats, "passes over the KITTI frames");
  app.add_option("--synthetic-frames", synth_frames, "synthetic OS1-64 scans");
  CLI11_PARSE(app, argc, argv);

  std::vector<om::Scan> kitti;
  for (int i = 0; i <= 5; ++i)
    if (om::testdata::exists(om::testdata::kitti_frame(i)))
      kitti.push_back(om::testdata::read_kitti_bin(om::testdata::kitti_frame(i), 0.1 * i));
  om::SlamConfig base;
  if (kitti.size() == 6) {
    base.sensor = om::SensorModel::kitti_hdl64e();
    base.T_base_lidar.translation() = Eigen::Vector3d(0, 0, 1.73);
    std::printf("KITTI 00 frames 0-5: %zu points/scan\n", kitti[0].points_lidar.size());
    om::SlamConfig odo = base;
    odo.mapping.enable_scan_to_map = false;
    odo.enable_loop_closure = false;
    print("kitti00", "odometry only", run(kitti, odo, repeats));
    om::SlamConfig plain = base;
    plain.loop.mode = om::LoopMode::kPlain;
    print("kitti00", "whole, plain loops", run(kitti, plain, repeats));
    print("kitti00", "whole, improved loops", run(kitti, base, repeats));
  } else {
    std::printf("KITTI frames absent under %s: skipped\n", ORCHARD_TEST_DATA_DIR);
  }
  const auto synth = synthetic_os1(synth_frames);
  std::printf("synthetic OS1-64 vineyard: %zu points/scan of 65536 pixels\n",
              synth[0].points_lidar.size());
  om::SlamConfig os1;
  os1.sensor = om::SensorModel::os1_64(1024);
  os1.T_base_lidar.translation() = Eigen::Vector3d(0, 0, 1.0);
  om::SlamConfig odo = os1;
  odo.mapping.enable_scan_to_map = false;
  odo.enable_loop_closure = false;
  print("synthetic-os1-64", "odometry only", run(synth, odo, 1));
  om::SlamConfig plain = os1;
  plain.loop.mode = om::LoopMode::kPlain;
  print("synthetic-os1-64", "whole, plain loops", run(synth, plain, 1));
  print("synthetic-os1-64", "whole, improved loops", run(synth, os1, 1));
  return 0;
}
