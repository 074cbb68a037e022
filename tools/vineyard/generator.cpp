#include "tools/vineyard/generator.hpp"

#include <nlohmann/json.hpp>

#include <chrono>
#include <future>
#include <filesystem>
#include <memory>
#include <stdexcept>

#include "common/atomic_file.hpp"
#include "common/map_server_io.hpp"
#include "tools/vineyard/lcm_log_writer.hpp"
#include "tools/vineyard/outputs.hpp"

namespace orchard::vineyard {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

std::string sequence_yaml(const GeneratorConfig& c, const OusterLidar& lidar, int64_t scans) {
  const Eigen::Isometry3d T = lidar.T_base_sensor();
  std::ostringstream os;
  os << "# KITTI-style sequence written by orchard-vineyard (map frame: ENU at the datum)\n"
     << "sensor: os1-" << lidar.rows() << "\n"
     << "metadata: " << c.lidar_metadata_path << "\n"
     << "rows: " << lidar.rows() << "\ncols: " << lidar.cols() << "\n"
     << "sweep_period_s: " << lidar.sweep_period_s() << "\n"
     << "sweep_interval_s: " << lidar.record_interval_s() << "\n"
     << "scans: " << scans << "\n"
     << "datum: {latitude_deg: " << c.world.datum.latitude_deg
     << ", longitude_deg: " << c.world.datum.longitude_deg
     << ", height_m: " << c.world.datum.height_m << "}\n"
     << "T_base_sensor: [";
  for (int r = 0; r < 3; ++r) {
    for (int k = 0; k < 4; ++k) os << (r + k ? ", " : "") << T.matrix()(r, k);
  }
  os << "]\n"
     << "velodyne: float32 x, y, z, intensity per returning point, sensor frame at the point's "
        "time (motion distortion not removed)\n"
     << "point_info: per point float32 time after sweep start [s], uint16 ring (0 = top beam), "
        "uint16 destaggered column, uint8 material, 3 padding bytes\n"
     << "times: sweep start [s] from drive start\n"
     << "poses: T_map_sensor at sweep start, 3x4 row-major\n"
     << "materials: [ground, grass, post, wire, trunk, foliage, bin, tractor, building, "
        "tree_trunk, tree_crown]\n";
  return os.str();
}

/// Where finished sweeps go, with the GNSS and truth messages due before each.
struct Sinks {
  const Trajectory& traj;
  const std::vector<GnssFix>& fixes;
  double truth_dt_s;
  std::string sensor_name;
  bool organised;
  std::unique_ptr<KittiWriter> kitti;
  std::unique_ptr<LcmLogWriter> log;
  std::size_t next_fix = 0;
  int64_t next_truth = 0;
  int64_t gnss_fixes = 0;

  void write(const Scan& scan) {
    if (kitti) kitti->write(scan);
    if (!log) return;
    // Everything stamped up to the end of this sweep goes first, merged by time, so that the
    // log stays in time order.
    const int64_t end_us = log->utime(scan.t_end_s);
    while (true) {
      const int64_t fix_us = next_fix < fixes.size() ? log->utime(fixes[next_fix].t_s) : INT64_MAX;
      const int64_t truth_us = log->utime(static_cast<double>(next_truth) * truth_dt_s);
      if (std::min(fix_us, truth_us) > end_us) break;
      if (fix_us <= truth_us) {
        log->write_gnss(fixes[next_fix++]);
        ++gnss_fixes;
      } else {
        log->write_truth(traj.at(static_cast<double>(next_truth++) * truth_dt_s));
      }
    }
    log->write_scan(scan, sensor_name, organised);
  }
};

/// The files every run writes: the truth grid, field.yaml, the route and the true trajectory.
void write_truth_files(const fs::path& tmp, const World& world, const common::Path& route,
                       const Trajectory& traj, const common::OccupancyGrid& grid,
                       const GeneratorConfig& c) {
  fs::create_directories(tmp / "grid");
  common::write_map_server((tmp / "grid" / "truth_grid.yaml").string(), grid);
  write_field_yaml((tmp / "field.yaml").string(), world);
  write_route_csv((tmp / "route.csv").string(), route);
  write_trajectory_tum((tmp / "truth_base_tum.txt").string(), traj, c.output.truth_rate_hz);
}

/// Casts sweeps 0 .. total-1 along the trajectory into the sinks; sweep i + 1 is cast while
/// sweep i is written.
void cast_sweeps(const OusterLidar& lidar, const Scene& scene, const Trajectory& traj,
                 const std::vector<double>& starts_s, Sinks& sinks, GenerateSummary& sum,
                 const ProgressFn& progress) {
  const auto total = static_cast<int64_t>(starts_s.size());
  const Eigen::Isometry3d T_base_sensor = lidar.T_base_sensor();
  const auto pose_fn = [&](double t) { return traj.T_map_base(t) * T_base_sensor; };
  std::future<void> writing;
  for (int64_t i = 0; i < total; ++i) {
    const auto ts = Clock::now();
    auto scan = std::make_shared<const Scan>(lidar.scan(scene, i, starts_s[static_cast<std::size_t>(i)], pose_fn));
    sum.sweep_wall_s += seconds_since(ts);
    sum.returns += static_cast<int64_t>(scan->returns());
    if (writing.valid()) writing.get();
    writing = std::async(std::launch::async, [&sinks, scan] { sinks.write(*scan); });
    ++sum.scans;
    if (progress) progress(i + 1, total);
  }
  if (writing.valid()) writing.get();
}

/// summary.json: the run's counts, sizes and speeds.
std::string summary_json(const GenerateSummary& sum, const GeneratorConfig& c) {
  const nlohmann::json j = {
      {"scans", sum.scans}, {"returns", sum.returns}, {"gnss_fixes", sum.gnss_fixes},
      {"lcm_events", sum.lcm_events}, {"drive_duration_s", sum.drive_duration_s},
      {"drive_length_m", sum.drive_length_m}, {"route", to_string(c.drive.route)},
      {"vehicle", c.drive.vehicle},
      {"rows", sum.rows}, {"primitives", sum.primitives},
      {"grid_occupied_fraction", sum.grid_occupied_fraction},
      {"sweep_wall_s", sum.sweep_wall_s}, {"total_wall_s", sum.total_wall_s},
      {"scans_per_s", sum.sweep_wall_s > 0 ? sum.scans / sum.sweep_wall_s : 0.0},
      {"record_rate_hz", c.lidar.record_rate_hz},
      {"start_utime", c.output.start_utime}, {"metadata", c.lidar_metadata_path}};
  return j.dump(2) + "\n";
}

}  // namespace

GenerateSummary generate(const GeneratorConfig& c, const GenerateOptions& o,
                         const ProgressFn& progress) {
  const auto t0 = Clock::now();
  GenerateSummary sum;
  const OusterLidar lidar(c.lidar_metadata_path == "nominal"
                              ? nominal_os1_64_metadata()
                              : common::read_ouster_metadata(c.lidar_metadata_path),
                          c.lidar);
  const World world = build_world(c.world);
  const Scene scene(world, c.scene);
  const common::Path route = make_route(world, c.drive);
  const Trajectory traj = drive_route(world, route, c.drive);
  const common::LocalEnu enu(c.world.datum);
  const std::vector<GnssFix> fixes = simulate_gnss(traj, enu, c.gnss);
  if (o.out_dir.empty()) throw std::invalid_argument("no output folder given");
  common::AtomicDir dir(o.out_dir, o.force);  // OUT.partial, renamed into place when complete
  const fs::path tmp = dir.partial();
  const common::OccupancyGrid grid = make_truth_grid(world, c.grid);
  write_truth_files(tmp, world, route, traj, grid, c);

  std::vector<double> starts_s;
  if (o.sweeps) {
    starts_s = sweep_start_times_s(traj.duration_s(), lidar.sweep_period_s(),
                                   lidar.record_interval_s(), o.max_scans);
  }
  const auto total = static_cast<int64_t>(starts_s.size());
  Sinks sinks{traj, fixes, 1.0 / c.output.truth_rate_hz, "os1-" + std::to_string(lidar.rows()),
              c.output.lcm_organised, nullptr, nullptr};
  if (c.output.kitti && total > 0) {
    sinks.kitti = std::make_unique<KittiWriter>((tmp / "kitti").string());
  }
  if (c.output.lcm_log && total > 0) {
    sinks.log = std::make_unique<LcmLogWriter>((tmp / "drive.lcmlog").string(),
                                               c.output.start_utime);
  }
  cast_sweeps(lidar, scene, traj, starts_s, sinks, sum, progress);
  if (sinks.kitti) {
    sinks.kitti->close();
    common::write_file_atomically((tmp / "kitti" / "sequence.yaml").string(),
                          sequence_yaml(c, lidar, sum.scans));
  }
  sum.gnss_fixes = sinks.gnss_fixes;
  if (sinks.log) sum.lcm_events = sinks.log->events();
  sinks.log.reset();

  sum.drive_duration_s = traj.duration_s();
  sum.drive_length_m = traj.length_m();
  sum.primitives = scene.primitive_count();
  sum.rows = static_cast<int>(world.rows.size());
  int64_t occupied = 0;
  for (int8_t v : grid.cells) occupied += v == common::OccupancyGrid::kOccupied;
  sum.grid_occupied_fraction = static_cast<double>(occupied) / static_cast<double>(grid.size());
  sum.total_wall_s = seconds_since(t0);
  common::write_file_atomically((tmp / "summary.json").string(), summary_json(sum, c));
  dir.commit();
  return sum;
}

}  // namespace orchard::vineyard
