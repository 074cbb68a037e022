#include "planner/io/grid_io.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "common/map_server_io.hpp"
#include "planner/io/mrpt_grid.hpp"
#include "tests/support/test_dir.hpp"

namespace orchard::planner::io {
namespace {

namespace fs = std::filesystem;

common::OccupancyGrid sample_grid() {
  common::OccupancyGrid g(53, 31, 0.2, -4.0, 7.6, 0);  // MRPT needs resolution-aligned origins
  std::mt19937 rng(42);
  std::uniform_int_distribution<int> d(0, 3);
  for (auto& c : g.cells) {
    const int k = d(rng);
    c = k == 0 ? -1 : k == 1 ? 100 : 0;
  }
  return g;
}

TEST(GridIo, MrptConversionKeepsGeometryAndCells) {
  const common::OccupancyGrid g = sample_grid();
  const auto m = to_mrpt(g);
  EXPECT_EQ(static_cast<int>(m.getSizeX()), g.width);
  EXPECT_EQ(static_cast<int>(m.getSizeY()), g.height);
  EXPECT_NEAR(m.getXMin(), g.origin_x_m, 1e-5);
  // MRPT's own world->cell mapping agrees with ours.
  const Eigen::Vector2d c = g.cell_center(17, 9);
  EXPECT_EQ(m.x2idx(static_cast<float>(c.x())), 17);
  EXPECT_EQ(m.y2idx(static_cast<float>(c.y())), 9);
  EXPECT_LT(m.getCell(17, 9) - (g.at(17, 9) == 100 ? 0.0f : g.at(17, 9) == 0 ? 1.0f : 0.5f), 0.02f);
  const common::OccupancyGrid back = from_mrpt(m);
  ASSERT_EQ(back.cells.size(), g.cells.size());
  for (std::size_t i = 0; i < g.cells.size(); ++i) {
    if (g.cells[i] < 0) {
      EXPECT_EQ(back.cells[i], -1);
    } else {
      EXPECT_NEAR(back.cells[i], g.cells[i], 2);
    }
  }
}

TEST(GridIo, LoadsBothFormatsByExtension) {
  const test_support::TestDir test_dir;
  const fs::path dir = test_dir.path();
  const common::OccupancyGrid g = sample_grid();
  common::write_map_server((dir / "m.yaml").string(), g);
  write_mrpt_gridmap((dir / "m.gridmap.gz").string(), g);
  const auto a = load_grid((dir / "m.yaml").string());
  const auto b = load_grid((dir / "m.gridmap.gz").string());
  EXPECT_EQ(a.cells, g.cells);
  EXPECT_EQ(b.width, g.width);
  int differ = 0;
  for (std::size_t i = 0; i < g.cells.size(); ++i) differ += (b.cells[i] < 0) != (g.cells[i] < 0) || std::abs(b.cells[i] - g.cells[i]) > 2;
  EXPECT_EQ(differ, 0);
  EXPECT_THROW(load_grid((dir / "m.png").string()), std::runtime_error);
  EXPECT_THROW(load_grid((dir / "missing.gridmap").string()), std::runtime_error);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace orchard::planner::io
