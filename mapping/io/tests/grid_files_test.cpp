// The grid's files (mapping/io writes what mapping/grid computes): map_server YAML+PGM read back
// by common's reader, the MRPT gridmap by MRPT's own gzip stream.
#include "mapping/io/grid_files.hpp"

#include <gtest/gtest.h>

#include <mrpt/io/CFileGZInputStream.h>
#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/serialization/CArchive.h>

#include <cmath>
#include <filesystem>
#include <unistd.h>
#include <vector>

#include "common/map_server_io.hpp"

namespace orchard::mapping::io {
namespace {

/// Flat ground around the sensor (1 m up) and a 10 cm post 4 m east, 1 m north.
std::vector<Eigen::Vector3f> post_scan() {
  std::vector<Eigen::Vector3f> pts;
  for (double x = -8; x <= 8; x += 0.1)
    for (double y = -8; y <= 8; y += 0.1) pts.emplace_back(x, y, -1.0);
  for (double z = -0.9; z < 0.5; z += 0.05)
    for (double a = 0; a < 2 * M_PI; a += 0.3)
      pts.emplace_back(4.0 + 0.05 * std::cos(a), 1.0 + 0.05 * std::sin(a), z);
  return pts;
}

TEST(GridFiles, RoundTripThroughMapServerAndMrpt) {
  grid::NavigationGridBuilder b;
  const auto dir = std::filesystem::temp_directory_path() /
                   ("orchard_grid_files_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  EXPECT_THROW(write_grid_files(b, dir.string()), std::runtime_error);  // nothing to write
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation().z() = 1.0;
  b.add_keyframe(T, post_scan());
  const GridFiles f = write_grid_files(b, dir.string());
  const common::OccupancyGrid back = common::read_map_server(f.yaml);
  const common::OccupancyGrid g = b.grid();
  ASSERT_EQ(back.width, g.width);
  ASSERT_EQ(back.height, g.height);
  EXPECT_EQ(back.cells, g.cells);
  mrpt::maps::COccupancyGridMap2D m;
  mrpt::io::CFileGZInputStream in(f.gridmap);
  auto arch = mrpt::serialization::archiveFrom(in);
  arch >> m;
  EXPECT_EQ(static_cast<int>(m.getSizeX()), g.width);
  EXPECT_LT(m.getPos(4.0, 1.0), 0.35f);  // MRPT keeps P(free): low at the post
  EXPECT_GT(m.getPos(2.0, -2.0), 0.5f);  // free ground on the way
  for (const auto& e : std::filesystem::directory_iterator(dir))  // no temporary left behind
    EXPECT_TRUE(e.path().extension() != ".tmp") << e.path();
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace orchard::mapping::io
