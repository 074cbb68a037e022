#include "mapping/app/grid_run.hpp"

#include <spdlog/spdlog.h>

#include <chrono>
#include <filesystem>

#include "common/atomic_file.hpp"
#include "common/map_server_io.hpp"
#include "mapping/app/offline.hpp"
#include "mapping/app/progress.hpp"
#include "mapping/io/grid_files.hpp"

namespace orchard::mapping::app {

nlohmann::json run_grid_from_poses(io::ScanSource& src, const MapperConfig& cfg,
                                   const GridRunOptions& opt) {
  common::AtomicDir dir(opt.out_dir);  // out_dir.partial, renamed into place when complete
  grid::NavigationGridBuilder builder(cfg.grid);
  ProgressBar bar(opt.progress);
  long frames = 0, with_pose = 0, used = 0;
  double build_s = 0.0;
  while (std::optional<io::LidarFrame> f = src.next()) {
    for (const std::string& w : src.take_warnings()) spdlog::warn("{}", w);
    ++frames;
    if (!f->T_map_sensor) continue;
    if (with_pose++ % std::max(1, opt.every) != 0) continue;
    io::sanitize(*f, cfg.slam.sensor.min_range_m, cfg.slam.sensor.max_range_m);
    const auto t0 = std::chrono::steady_clock::now();
    builder.add_keyframe(*f->T_map_sensor, f->points_m);
    build_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ++used;
    bar.update(src.progress(), frames);
  }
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
