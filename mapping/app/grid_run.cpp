#include "mapping/app/grid_run.hpp"

#include <spdlog/spdlog.h>

#include <chrono>
#include <filesystem>

#include "common/atomic_file.hpp"
#include "common/map_server_io.hpp"
#include "mapping/app/offline.hpp"
#include "mapping/app/progress.hpp"
#include "mapping/core/odometry.hpp"
#include "mapping/io/grid_files.hpp"

namespace orchard::mapping::app {

nlohmann::json run_grid_from_poses(io::ScanSource& src, const MapperConfig& cfg,
                                   const GridRunOptions& opt) {
  common::AtomicDir dir(opt.out_dir);  // out_dir.partial, renamed into place when complete
  grid::NavigationGridBuilder builder(cfg.grid);
  ProgressBar bar(opt.progress, stderr, opt.progress_line_period_s);
  long frames = 0, with_pose = 0, used = 0;
  std::int64_t next_utime_us = 0;
  double build_s = 0.0;
  // A chosen frame waits for the next posed frame: the motion between their (sweep-start)
  // poses deskews its points to the sweep start, where its pose holds (a sweep at 1 m/s smears
  // by up to 0.1 m, a whole cell, otherwise). The last frame goes in as it is.
  std::optional<io::LidarFrame> pending;
  const auto add = [&](io::LidarFrame& f, const Eigen::Isometry3d* T_map_next) {
    io::sanitize(f, cfg.slam.sensor.min_range_m, cfg.slam.sensor.max_range_m);
    const auto t0 = std::chrono::steady_clock::now();
    if (T_map_next && f.time_offset_s.size() == f.size()) {
      const double period_s = 1e-6 * static_cast<double>(next_utime_us - f.utime_us);
      const PointCloud pts = deskew_points(
          f.points_m, f.time_offset_s, f.T_map_sensor->inverse() * *T_map_next,
          period_s > 0.0 ? period_s : cfg.slam.sensor.scan_period_s);
      builder.add_keyframe(*f.T_map_sensor, pts);
    } else {
      builder.add_keyframe(*f.T_map_sensor, f.points_m);
    }
    build_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ++used;
  };
  while (std::optional<io::LidarFrame> f = src.next()) {
    for (const std::string& w : src.take_warnings()) spdlog::warn("{}", w);
    ++frames;
    if (!f->T_map_sensor) continue;
    if (pending) {
      next_utime_us = f->utime_us;
      add(*pending, &*f->T_map_sensor);
      pending.reset();
    }
    if (with_pose++ % std::max(1, opt.every) != 0) continue;
    pending = std::move(f);
    bar.update(src.progress(), frames);
  }
  if (pending) add(*pending, nullptr);
  bar.finish(frames);
  if (used == 0) throw std::runtime_error(src.describe() + ": no frame carries a known pose");
  const io::GridFiles files = io::write_grid_files(builder, dir.partial().string(), "grid", cfg.datum);
  nlohmann::json j = {{"source", src.describe()},
                      {"frames", frames},
                      {"frames_with_pose", with_pose},
                      {"frames_used", used},
                      {"grid_ms_per_frame", 1e3 * build_s / static_cast<double>(used)},
                      {"obstacle_points", builder.stats().obstacle_points},
                      {"yaml", files.yaml},
                      {"gridmap", files.gridmap}};
  if (!opt.truth_grid_yaml.empty()) {
    const common::OccupancyGrid truth = common::read_map_server(opt.truth_grid_yaml);
    const common::OccupancyGrid g = builder.grid();
    const grid::GridComparison c0 = grid::compare_obstacles(g, truth, 0);
    const grid::GridComparison c1 = grid::compare_obstacles(g, truth, 1);
    j["truth"] = {{"obstacle_iou", c0.iou},     {"obstacle_iou_tol1", c1.iou},
                  {"precision", c0.precision},  {"recall", c0.recall},
                  {"estimate_occupied", c0.estimate_occupied},
                  {"truth_occupied", c0.truth_occupied}};
  }
  publish_paths(j, dir);
  common::write_file_atomically(dir.path("grid_summary.json"), j.dump(2) + "\n");
  dir.commit();
  return j;
}

}  // namespace orchard::mapping::app
