#include "mapping/grid/grid_files.hpp"

#include <filesystem>

#include "common/map_server_io.hpp"

namespace orchard::mapping::grid {

GridFiles write_grid_files(const NavigationGridBuilder& builder, const std::string& dir,
                           const std::string& stem) {
  const std::filesystem::path base = std::filesystem::path(dir) / stem;
  GridFiles files{base.string() + ".yaml", base.string() + ".pgm", base.string() + ".gridmap"};
  // Trinary cells with map_saver's thresholds (0.65 / 0.196), so that map_server reads
  // unknown (205) back as unknown.
  common::write_map_server(files.yaml, builder.grid(), common::MapWriteOptions{});
  builder.save_mrpt_gridmap(files.gridmap);
  return files;
}

}  // namespace orchard::mapping::grid
