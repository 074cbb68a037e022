// Vineyard evaluation of the SLAM pipeline (the paper's Table 1 on a simulated drive): the
// simulated OS1-64 inspection loop from tools/vineyard with its ground truth, run through
// SlamPipeline in four set-ups (odometry only, plain LeGO-LOAM loop closure, the improved
// descriptor loop closure, improved + RTK factors). Prints time per scan, CPU %, trajectory
// error and loop statistics side by side.
#include "common/ouster_metadata.hpp"
#include "mapping/core/slam_pipeline.hpp"
#include "tools/vineyard/drive.hpp"
#include "tools/vineyard/gnss.hpp"
#include "tools/vineyard/lidar.hpp"
#include "tools/vineyard/raycast.hpp"
#include "tools/vineyard/world.hpp"
#include "tests/mapping/vineyard_scan.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <string>

namespace om = orchard::mapping;
namespace ov = orchard::vineyard;

namespace {

struct Data {
  std::vector<om::Scan> scans;
  std::vector<Eigen::Isometry3d> truth_T_map_base;  // at each scan's start
  std::vector<om::GnssFix> fixes;
  om::SensorModel sensor;
  Eigen::Isometry3d T_base_lidar = Eigen::Isometry3d::Identity();
  Eigen::Vector3d antenna_base_m = Eigen::Vector3d::Zero();
  double length_m = 0.0;
};

using om::testing::to_core;

Data simulate(double field_w, double field_l, double speed, int max_frames, int threads) {
  ov::WorldConfig wc;
  wc.field.width_m = field_w;
  wc.field.length_m = field_l;
  const ov::World world = ov::build_world(wc);
  const ov::Scene scene(world);  // held for the whole run (the scans are generated up front)
  ov::DriveConfig dc;
  dc.speed_mps = speed;
  const auto route = ov::make_route(world, dc);
  const ov::Trajectory traj = ov::drive_route(world, route, dc);
  const auto meta = orchard::common::read_ouster_metadata(
      std::string(ORCHARD_TEST_DATA_DIR) + "/lidar/ouster/OS-1-64_sensor_config_reduced.json");
  ov::LidarConfig lc;
  lc.threads = threads;
  const ov::OusterLidar lidar(meta, lc);
  Data d;
  d.sensor.columns = lidar.cols();
  for (size_t i = 0; i < meta.beam_altitude_deg.size(); ++i)
    d.sensor.beam_altitudes_rad.push_back(meta.altitude_rad(static_cast<int>(i)));
  d.sensor.scan_period_s = lidar.sweep_period_s();
  d.T_base_lidar = lidar.T_base_sensor();
  const int frames = std::min(max_frames, static_cast<int>(traj.duration_s() * 10.0));
  auto pose_fn = [&](double t) { return traj.T_map_base(t) * lidar.T_base_sensor(); };
  for (int k = 0; k < frames; ++k) {
    const double t = k * lidar.sweep_period_s();
    d.scans.push_back(to_core(lidar.scan(scene, k, t, pose_fn)));
    d.truth_T_map_base.push_back(traj.T_map_base(t));
    if (k % 100 == 0) std::fprintf(stderr, "\rsimulating %d/%d", k, frames);
  }
  std::fprintf(stderr, "\n");
  d.length_m = traj.at(frames * lidar.sweep_period_s()).s_m;
  ov::GnssConfig gc;
  d.antenna_base_m = gc.primary_antenna_m;
  for (const auto& f : ov::simulate_gnss(traj, orchard::common::LocalEnu(wc.datum), gc)) {
    if (f.t_s > frames * lidar.sweep_period_s()) break;
    om::GnssFix g;
    g.stamp_s = f.t_s;
    g.p_enu_m = f.p_map_m;
    g.std_enu_m = Eigen::Vector3d(f.std_east_m, f.std_north_m, f.std_up_m);
    g.fix_quality = f.fix_quality;
    d.fixes.push_back(g);
  }
  return d;
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(p * static_cast<double>(v.size() - 1))];
}

struct Row {
  std::string name;
  double p50_ms, p99_ms, cpu_p50_ms, cpu_p99_ms, mean_odom_ms, cpu_pct, rmse_m, max_err_m, end_drift_pct;
  int keyframes, loops, rejected;
  double graph_error;
  std::string reasons;
};

double thread_cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

bool g_verbose = false;
bool g_no_deskew = false;
bool g_no_s2m = false;

Row run(const Data& d, const std::string& name, bool loops, om::LoopMode mode, bool rtk) {
  om::SlamConfig cfg;
  cfg.sensor = d.sensor;
  cfg.T_base_lidar = d.T_base_lidar;
  cfg.antenna_base_m = d.antenna_base_m;
  cfg.enable_loop_closure = loops;
  cfg.loop.mode = mode;
  cfg.deskew = !g_no_deskew;
  cfg.mapping.enable_scan_to_map = !g_no_s2m;
  const orchard::common::SteadyClock clock;
  om::SlamPipeline slam(cfg, clock);
  const std::clock_t c0 = std::clock();
  const auto w0 = std::chrono::steady_clock::now();
  Eigen::Isometry3d last = Eigen::Isometry3d::Identity();
  std::vector<double> cpu_ms;
  for (size_t i = 0; i < d.scans.size(); ++i) {
    const double c_start = thread_cpu_ms();
    const om::FrameReport f = slam.process(d.scans[i]);
    cpu_ms.push_back(thread_cpu_ms() - c_start);
    const Eigen::Isometry3d T_base = f.T_map_lidar * d.T_base_lidar.inverse();
    if (g_verbose && i > 0) {
      const Eigen::Isometry3d est = last.inverse() * T_base;
      const Eigen::Isometry3d tru = d.truth_T_map_base[i - 1].inverse() * d.truth_T_map_base[i];
      std::fprintf(stderr, "frame %zu est %.3f %.3f %.3f yaw %.2f | true %.3f %.3f %.3f yaw %.2f | s2m %d kf %d\n",
                   i, est.translation().x(), est.translation().y(), est.translation().z(),
                   est.linear().eulerAngles(2, 1, 0)[0] * 57.3, tru.translation().x(),
                   tru.translation().y(), tru.translation().z(),
                   tru.linear().eulerAngles(2, 1, 0)[0] * 57.3, f.scan_to_map_used, f.keyframe);
    }
    last = T_base;
    if (i % 50 == 0) std::fprintf(stderr, "\r%-10s %zu/%zu", name.c_str(), i, d.scans.size());
  }
  if (rtk)
    for (const auto& f : d.fixes) slam.add_gnss(f);
  const om::SlamResult res = slam.finish();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
  const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  std::fprintf(stderr, "\n");
  Row row{name, percentile(res.stats.frame_total_ms, 0.5), percentile(res.stats.frame_total_ms, 0.99),
          percentile(cpu_ms, 0.5), percentile(cpu_ms, 0.99),
          0, 100.0 * cpu / wall, 0, 0, 0, res.stats.keyframes, res.stats.loops.accepted, 0,
          res.stats.graph.final_error, ""};
  for (double v : res.stats.frame_odometry_ms) row.mean_odom_ms += v / res.stats.frame_odometry_ms.size();
  for (const auto& [why, n] : res.stats.loops.rejected) {
    row.rejected += n;
    row.reasons += why + "=" + std::to_string(n) + " ";
  }
  // Georeferenced runs are compared directly in ENU; others after aligning the first pose.
  const Eigen::Isometry3d T_align =
      res.georeferenced ? Eigen::Isometry3d::Identity()
                        : d.truth_T_map_base.front() * res.trajectory.front().T_map_base.inverse();
  double sq = 0.0;
  for (size_t i = 0; i < res.trajectory.size(); ++i) {
    const double e = ((T_align * res.trajectory[i].T_map_base).translation() -
                      d.truth_T_map_base[i].translation()).norm();
    sq += e * e;
    row.max_err_m = std::max(row.max_err_m, e);
  }
  row.rmse_m = std::sqrt(sq / static_cast<double>(res.trajectory.size()));
  const double end_err = ((T_align * res.trajectory.back().T_map_base).translation() -
                          d.truth_T_map_base.back().translation()).norm();
  row.end_drift_pct = 100.0 * end_err / std::max(1e-9, d.length_m);
  return row;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"SLAM evaluation on the simulated vineyard inspection loop (prints a table)"};
  double width = 30, length = 40, speed = 1.0;
  int frames = 100000, threads = 2;
  std::string only;
  app.add_option("--field-width", width, "plot width east [m]");
  app.add_option("--field-length", length, "plot length north [m]");
  app.add_option("--speed", speed, "drive speed [m/s]");
  app.add_option("--max-frames", frames, "stop after this many scans");
  app.add_option("--sim-threads", threads, "ray-casting threads (the SLAM runs on one)");
  app.add_option("--only", only, "run one set-up: odom, plain, improved, rtk");
  app.add_flag("--verbose", g_verbose, "print estimated vs true motion per scan");
  app.add_flag("--no-deskew", g_no_deskew, "ablation: no motion deskew");
  app.add_flag("--no-scan-to-map", g_no_s2m, "ablation: feature odometry only");
  CLI11_PARSE(app, argc, argv);
  const Data d = simulate(width, length, speed, frames, threads);
  std::printf("vineyard drive: %zu scans, %.1f m, %.0f points/scan (65,536 pixels)\n",
              d.scans.size(), d.length_m,
              d.scans.empty() ? 0.0 : static_cast<double>(d.scans[0].points_lidar.size()));
  std::vector<Row> rows;
  if (only.empty() || only == "odom") rows.push_back(run(d, "odom_only", false, om::LoopMode::kImproved, false));
  if (only.empty() || only == "plain") rows.push_back(run(d, "plain", true, om::LoopMode::kPlain, false));
  if (only.empty() || only == "improved") rows.push_back(run(d, "improved", true, om::LoopMode::kImproved, false));
  if (only.empty() || only == "rtk") rows.push_back(run(d, "improved+rtk", true, om::LoopMode::kImproved, true));
  std::printf("%-13s %8s %8s %8s %8s %9s %6s %8s %8s %8s %5s %6s %9s  %s\n", "setup",
              "wall_p50", "wall_p99", "cpu_p50", "cpu_p99",
              "odom_ms", "cpu%", "rmse_m", "max_m", "drift%", "kf", "loops", "graph_err",
              "rejected");
  for (const auto& r : rows)
    std::printf("%-13s %8.1f %8.1f %8.1f %8.1f %9.1f %6.0f %8.3f %8.3f %8.2f %5d %6d %9.3g  %s\n",
                r.name.c_str(), r.p50_ms, r.p99_ms, r.cpu_p50_ms, r.cpu_p99_ms, r.mean_odom_ms, r.cpu_pct, r.rmse_m,
                r.max_err_m, r.end_drift_pct, r.keyframes, r.loops, r.graph_error,
                r.reasons.c_str());
  return 0;
}
