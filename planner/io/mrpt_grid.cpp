#include "planner/io/mrpt_grid.hpp"

#include <mrpt/io/CFileGZInputStream.h>
#include <mrpt/io/CFileGZOutputStream.h>
#include <mrpt/serialization/CArchive.h>

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "common/atomic_file.hpp"

namespace orchard::planner::io {

mrpt::maps::COccupancyGridMap2D to_mrpt(const common::OccupancyGrid& grid) {
  common::validate_grid(grid);
  mrpt::maps::COccupancyGridMap2D m;
  // MRPT snaps the extent to multiples of the resolution: fill each MRPT cell from the grid
  // cell under its centre (unknown outside), so an unaligned origin shifts by < half a cell.
  const float res = static_cast<float>(grid.resolution_m);
  m.setSize(static_cast<float>(grid.origin_x_m), static_cast<float>(grid.origin_x_m + grid.width_m()),
            static_cast<float>(grid.origin_y_m), static_cast<float>(grid.origin_y_m + grid.height_m()), res, 0.5f);
  for (int y = 0; y < static_cast<int>(m.getSizeY()); ++y) {
    for (int x = 0; x < static_cast<int>(m.getSizeX()); ++x) {
      const auto c = grid.world_to_cell(m.idx2x(x), m.idx2y(y));
      const int8_t v = c ? grid.at(c->x(), c->y()) : common::OccupancyGrid::kUnknown;
      m.setCell(x, y, v < 0 ? 0.5f : 1.0f - static_cast<float>(v) / 100.0f);
    }
  }
  return m;
}

common::OccupancyGrid from_mrpt(const mrpt::maps::COccupancyGridMap2D& map) {
  common::OccupancyGrid g(static_cast<int>(map.getSizeX()), static_cast<int>(map.getSizeY()),
                          map.getResolution(), map.getXMin(), map.getYMin());
  for (int y = 0; y < g.height; ++y) {
    for (int x = 0; x < g.width; ++x) {
      const float p = map.getCell(x, y);
      g.at(x, y) = std::abs(p - 0.5f) < 0.01f
                       ? common::OccupancyGrid::kUnknown
                       : static_cast<int8_t>(std::lround(100.0 * (1.0 - p)));
    }
  }
  return g;
}

common::OccupancyGrid read_mrpt_gridmap(const std::string& path) {
  mrpt::maps::COccupancyGridMap2D m;
  try {
    mrpt::io::CFileGZInputStream f(path);
    auto arch = mrpt::serialization::archiveFrom(f);
    arch >> m;
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": cannot read an MRPT COccupancyGridMap2D: " + e.what());
  }
  if (m.getSizeX() == 0 || m.getSizeY() == 0) throw std::runtime_error(path + ": the MRPT grid map is empty");
  return from_mrpt(m);
}

void write_mrpt_gridmap(const std::string& path, const common::OccupancyGrid& grid) {
  const mrpt::maps::COccupancyGridMap2D m = to_mrpt(grid);
  common::write_file_atomically_via(path, [&](const std::string& tmp) {
    try {
      mrpt::io::CFileGZOutputStream f(tmp);
      auto arch = mrpt::serialization::archiveFrom(f);
      arch << m;
      f.close();
    } catch (const std::exception& e) {
      throw std::runtime_error(path + ": cannot write the MRPT grid map: " + e.what());
    }
  });
}

}  // namespace orchard::planner::io
