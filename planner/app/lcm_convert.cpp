#include "planner/app/lcm_convert.hpp"

#include <stdexcept>

namespace orchard::planner::app {

orchard::path_t to_lcm(const common::Path& path, int64_t path_id, int64_t utime) {
  orchard::path_t m;
  m.utime = utime;
  m.path_id = path_id;
  m.frame = "map";
  m.num_samples = static_cast<int32_t>(path.size());
  for (const auto& s : path.samples()) {
    m.x_m.push_back(s.x_m);
    m.y_m.push_back(s.y_m);
    m.yaw_rad.push_back(s.yaw_rad);
    m.curvature_radpm.push_back(s.curvature_radpm);
    m.speed_mps.push_back(s.speed_mps);
    m.s_m.push_back(s.s_m);
    m.segment_kind.push_back(static_cast<int8_t>(s.kind));
  }
  return m;
}

std::optional<common::Path> to_core(const orchard::path_t& msg, std::string& error) {
  const auto n = static_cast<std::size_t>(std::max(0, msg.num_samples));
  if (msg.num_samples < 0 || msg.x_m.size() != n || msg.y_m.size() != n || msg.yaw_rad.size() != n ||
      msg.curvature_radpm.size() != n || msg.speed_mps.size() != n || msg.s_m.size() != n ||
      msg.segment_kind.size() != n) {
    error = "path_t arrays disagree with num_samples " + std::to_string(msg.num_samples);
    return std::nullopt;
  }
  if (msg.frame != "map") {
    error = "path_t frame '" + msg.frame + "' is not 'map'";
    return std::nullopt;
  }
  std::vector<common::PathSample> samples(n);
  for (std::size_t i = 0; i < n; ++i) {
    const int8_t k = msg.segment_kind[i];
    if (k < orchard::path_t::SEGMENT_ROW || k > orchard::path_t::SEGMENT_TRANSIT) {
      error = "path_t sample " + std::to_string(i) + " has unknown segment kind " + std::to_string(k);
      return std::nullopt;
    }
    samples[i] = {msg.x_m[i], msg.y_m[i], msg.yaw_rad[i], msg.curvature_radpm[i], msg.speed_mps[i],
                  msg.s_m[i], static_cast<common::SegmentKind>(k)};
  }
  return common::Path(std::move(samples));
}

std::optional<common::OccupancyGrid> to_core(const orchard::grid_map_t& msg, std::string& error) {
  common::OccupancyGrid g;
  g.resolution_m = msg.resolution_m;
  g.origin_x_m = msg.origin_x_m;
  g.origin_y_m = msg.origin_y_m;
  g.width = msg.width;
  g.height = msg.height;
  g.cells = msg.cells;
  if (msg.num_cells != static_cast<int64_t>(msg.cells.size())) {
    error = "grid_map_t num_cells " + std::to_string(msg.num_cells) + " disagrees with its array";
    return std::nullopt;
  }
  try {
    common::validate_grid(g);
  } catch (const std::invalid_argument& e) {
    error = std::string("grid_map_t: ") + e.what();
    return std::nullopt;
  }
  return g;
}

orchard::grid_map_t to_lcm(const common::OccupancyGrid& grid, int64_t utime) {
  orchard::grid_map_t m;
  m.utime = utime;
  m.frame = "map";
  m.resolution_m = grid.resolution_m;
  m.origin_x_m = grid.origin_x_m;
  m.origin_y_m = grid.origin_y_m;
  m.width = grid.width;
  m.height = grid.height;
  m.num_cells = static_cast<int32_t>(grid.cells.size());
  m.cells = grid.cells;
  return m;
}

}  // namespace orchard::planner::app
