#include "mapping/io/grid_files.hpp"

#include <filesystem>
#include <span>
#include <stdexcept>

#include "common/map_server_io.hpp"
#include "common/atomic_file.hpp"

namespace orchard::mapping::io {

GridFiles write_grid_files(const grid::NavigationGridBuilder& builder, const std::string& dir,
                           const std::string& stem, const std::optional<common::Datum>& datum) {
  const std::filesystem::path base = std::filesystem::path(dir) / stem;
  GridFiles files{base.string() + ".yaml", base.string() + ".pgm", base.string() + ".gridmap"};
  if (builder.stats().keyframes == 0)
    throw std::runtime_error(base.string() + ": no keyframe in the grid, nothing to write");
  // Trinary cells with map_saver's thresholds (0.65 / 0.196), so that map_server reads
  // unknown (205) back as unknown.
  common::OccupancyGrid grid = builder.grid();
  grid.datum = datum;
  common::write_map_server(files.yaml, grid, common::MapWriteOptions{});
  std::vector<std::uint8_t> gz;
  try {
    gz = builder.mrpt_gridmap_gz();
  } catch (const std::exception& e) {
    throw std::runtime_error(files.gridmap + ": " + e.what());
  }
  common::write_file_atomically(files.gridmap, std::span<const std::uint8_t>(gz));
  return files;
}

}  // namespace orchard::mapping::io
