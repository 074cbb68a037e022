#include "planner/io/grid_io.hpp"

#include <stdexcept>

#include "common/map_server_io.hpp"
#include "planner/io/mrpt_grid.hpp"

namespace orchard::planner::io {
namespace {

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

common::OccupancyGrid load_grid(const std::string& path) {
  if (ends_with(path, ".yaml") || ends_with(path, ".yml")) return common::read_map_server(path);
  if (ends_with(path, ".gridmap") || ends_with(path, ".gridmap.gz")) return read_mrpt_gridmap(path);
  throw std::runtime_error(path + ": unknown grid format (expected a map_server .yaml or an MRPT .gridmap)");
}

}  // namespace orchard::planner::io
