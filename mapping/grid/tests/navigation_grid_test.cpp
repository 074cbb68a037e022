#include <gtest/gtest.h>

#include <mrpt/io/CMemoryStream.h>
#include <mrpt/io/zip.h>
#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/serialization/CArchive.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <numbers>
#include <random>

#include "common/grid_map.hpp"
#include "mapping/grid/navigation_grid.hpp"

namespace orchard::mapping::grid {
namespace {

using Cloud = std::vector<Eigen::Vector3f>;
constexpr std::int8_t kOcc = common::OccupancyGrid::kOccupied;
constexpr std::int8_t kFree = common::OccupancyGrid::kFree;
constexpr std::int8_t kUnknown = common::OccupancyGrid::kUnknown;

/// Ground z(x, y) = slope * x; the sensor sits `h` above it at `s` (map frame).
struct Scene {
  double slope = 0.0;
  double ground(double x) const { return slope * x; }
};

/// A LiDAR-like scan in the sensor frame: ground returns on rings around the sensor (except
/// behind the posts), vertical posts as columns of points, an overhang and a low stone.
Cloud make_scan(const Scene& s, const Eigen::Vector2d& sensor_xy, double sensor_h,
                const std::vector<Eigen::Vector2d>& posts, std::mt19937& rng) {
  std::normal_distribution<double> noise(0.0, 0.01);
  const double sz = s.ground(sensor_xy.x()) + sensor_h;
  Cloud c;
  auto add = [&](double x, double y, double z) {
    c.emplace_back(static_cast<float>(x - sensor_xy.x()), static_cast<float>(y - sensor_xy.y()),
                   static_cast<float>(z - sz));
  };
  for (double r = 1.0; r < 12.0; r += 0.1) {
    for (int k = 0; k < 720; ++k) {
      const double a = k * std::numbers::pi / 360.0;
      const double x = sensor_xy.x() + r * std::cos(a), y = sensor_xy.y() + r * std::sin(a);
      bool shadow = false;
      for (const auto& p : posts) {
        const Eigen::Vector2d d = p - sensor_xy;
        const double pr = d.norm();
        const double da = std::remainder(a - std::atan2(d.y(), d.x()), 2 * std::numbers::pi);
        shadow |= r > pr && std::abs(da) * pr < 0.25;
      }
      if (!shadow) add(x, y, s.ground(x) + noise(rng));
    }
  }
  for (const auto& p : posts) {
    for (double z = 0.05; z < 1.5; z += 0.05) {
      for (int k = 0; k < 12; ++k) {
        const double a = k * std::numbers::pi / 6.0;
        add(p.x() + 0.1 * std::cos(a), p.y() + 0.1 * std::sin(a), s.ground(p.x()) + z);
      }
    }
  }
  for (double x = -1.0; x <= 1.0; x += 0.05) add(x + sensor_xy.x(), sensor_xy.y() + 5.0, 2.5);
  for (double x = -0.2; x <= 0.2; x += 0.05) add(sensor_xy.x() + x, sensor_xy.y() - 4.0, 0.1);
  return c;
}

std::int8_t cell_at(const common::OccupancyGrid& g, double x, double y) {
  const auto c = g.world_to_cell(x, y);
  return c ? g.at(c->x(), c->y()) : std::int8_t{-2};
}

Eigen::Isometry3d pose_at(const Scene& s, const Eigen::Vector2d& xy, double h) {
  return Eigen::Isometry3d(Eigen::Translation3d(xy.x(), xy.y(), s.ground(xy.x()) + h));
}

class NavigationGridTest : public ::testing::TestWithParam<double> {};

TEST_P(NavigationGridTest, PostsAreObstaclesOverhangAndStonesAreNot) {
  Scene scene{GetParam()};
  std::mt19937 rng(42);
  const std::vector<Eigen::Vector2d> posts{{5.0, 0.0}, {-3.0, 3.0}};
  NavigationGridBuilder b;
  const Cloud scan = make_scan(scene, {0, 0}, 1.0, posts, rng);
  b.add_keyframe(pose_at(scene, {0, 0}, 1.0), scan);
  const common::OccupancyGrid g = b.grid();
  EXPECT_EQ(cell_at(g, 5.0, 0.0), kOcc);
  EXPECT_EQ(cell_at(g, -3.0, 3.0), kOcc);
  EXPECT_EQ(cell_at(g, 2.5, 0.0), kFree);     // in front of the post
  EXPECT_EQ(cell_at(g, 6.0, 0.0), kUnknown);  // in its shadow
  EXPECT_EQ(cell_at(g, 0.0, 5.0), kFree);     // under the 2.5 m overhang
  EXPECT_EQ(cell_at(g, 0.0, -4.0), kFree);    // the 0.1 m stone
  EXPECT_EQ(cell_at(g, 9.0, -6.0), kFree);    // far ground, sloped or not
  int occupied = 0;
  for (auto v : g.cells) occupied += v == kOcc;
  EXPECT_LT(occupied, 40);  // the two posts only (about 3x3 cells each), no ground
  EXPECT_EQ(b.stats().keyframes, 1);
}

INSTANTIATE_TEST_SUITE_P(Slopes, NavigationGridTest, ::testing::Values(0.0, 0.1));

// A tree crown whose underside is 3 m up, beyond where the ground is seen (hidden behind a
// row): the crown's own lowest returns must not pass for the ground under it.
TEST(NavigationGrid, OverhangOverUnseenGroundIsNoObstacle) {
  Cloud scan;
  for (double r = 1.0; r < 5.0; r += 0.1) {
    for (int k = 0; k < 720; ++k) {
      const double a = k * std::numbers::pi / 360.0;
      scan.emplace_back(static_cast<float>(r * std::cos(a)), static_cast<float>(r * std::sin(a)),
                        -1.0f);
    }
  }
  for (double x = 8.0; x < 10.0; x += 0.05) {
    for (double y = -1.0; y < 1.0; y += 0.05) {
      for (double z = 3.0; z < 4.0; z += 0.1) {
        scan.emplace_back(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z - 1.0));
      }
    }
  }
  NavigationGridBuilder b;
  b.add_keyframe(pose_at(Scene{}, {0, 0}, 1.0), scan);
  const common::OccupancyGrid g = b.grid();
  for (double x = 8.05; x < 10.0; x += 0.1) EXPECT_NE(cell_at(g, x, 0.05), kOcc) << x;
  EXPECT_EQ(b.stats().obstacle_points, 0);
}

TEST(NavigationGrid, LaterKeyframesClearAMovedObstacle) {
  Scene scene;
  std::mt19937 rng(7);
  NavigationGridBuilder b;
  b.add_keyframe(pose_at(scene, {0, 0}, 1.0), make_scan(scene, {0, 0}, 1.0, {{3.0, 0.0}}, rng));
  EXPECT_EQ(cell_at(b.grid(), 3.0, 0.0), kOcc);
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector2d at(-1.0 + 0.5 * i, 1.0);
    b.add_keyframe(pose_at(scene, at, 1.0), make_scan(scene, at, 1.0, {}, rng));
  }
  EXPECT_EQ(cell_at(b.grid(), 3.0, 0.0), kFree);
  EXPECT_EQ(b.stats().keyframes, 5);
}

/// Ground returns along +x (z = -1 in the sensor frame, the sensor 1 m up) and, when `post`,
/// a column of returns 0.5-1.5 m up at (5.05, 0.05), the centre of a cell.
Cloud line_scan(bool post) {
  Cloud c;
  for (double x = 1.0; x < 10.0; x += 0.1) c.emplace_back(static_cast<float>(x), 0.0f, -1.0f);
  if (post) {
    for (double z = -0.5; z <= 0.5; z += 0.1) c.emplace_back(5.05f, 0.05f, static_cast<float>(z));
  }
  return c;
}

// One keyframe sees a post; six later keyframes from the same place see past it (their rays
// cross its cell). Log-odds: hits * weight - passes, in units of one pass: 3 - 6 < 0 clears
// the cell, 10 - 6 > 0 keeps it.
TEST(NavigationGrid, OccupiedEvidenceWeightSetsHowManyPassesClearAHit) {
  for (const double weight : {3.0, 10.0}) {
    GridConfig cfg;
    cfg.occupied_evidence_weight = weight;
    NavigationGridBuilder b(cfg);
    const Eigen::Isometry3d T = pose_at(Scene{}, {0, 0}, 1.0);
    b.add_keyframe(T, line_scan(true));
    ASSERT_EQ(cell_at(b.grid(), 5.05, 0.05), kOcc);
    for (int i = 0; i < 6; ++i) b.add_keyframe(T, line_scan(false));
    EXPECT_EQ(cell_at(b.grid(), 5.05, 0.05) == kOcc, weight > 6.0) << "weight " << weight;
    EXPECT_EQ(cell_at(b.grid(), 3.05, 0.05), kFree);
  }
}

// A return marks the cells whose square lies within obstacle_dilation_m of it: for a return at
// a cell centre and 0.06 m, the cell and its four edge neighbours (0.05 m away), not the
// diagonal ones (0.071 m away).
TEST(NavigationGrid, DilationMarksTheCellsWithinTheDistanceOfAReturn) {
  for (const double d : {0.0, 0.06}) {
    GridConfig cfg;
    cfg.obstacle_dilation_m = d;
    cfg.fill_enclosed_m = 0.0;
    NavigationGridBuilder b(cfg);
    b.add_keyframe(pose_at(Scene{}, {0, 0}, 1.0), line_scan(true));
    const common::OccupancyGrid g = b.grid();
    int occupied = 0;
    for (auto v : g.cells) occupied += v == kOcc;
    EXPECT_EQ(occupied, d > 0.0 ? 5 : 1) << "dilation " << d;
    EXPECT_EQ(cell_at(g, 5.05, 0.15) == kOcc, d > 0.0);
    EXPECT_EQ(cell_at(g, 4.95, 0.05) == kOcc, d > 0.0);
    EXPECT_NE(cell_at(g, 5.15, 0.15), kOcc);
  }
}

TEST(NavigationGrid, GrowsForKeyframesOutsideTheGrid) {
  Scene scene;
  std::mt19937 rng(3);
  NavigationGridBuilder b;
  b.add_keyframe(pose_at(scene, {0, 0}, 1.0), make_scan(scene, {0, 0}, 1.0, {{2.0, 0.0}}, rng));
  b.add_keyframe(pose_at(scene, {40, 10}, 1.0),
                 make_scan(scene, {40, 10}, 1.0, {{43.0, 10.0}}, rng));
  const common::OccupancyGrid g = b.grid();
  EXPECT_EQ(cell_at(g, 2.0, 0.0), kOcc);  // kept through the resize
  EXPECT_EQ(cell_at(g, 43.0, 10.0), kOcc);
  EXPECT_NEAR(std::remainder(g.origin_x_m, 0.1), 0.0, 1e-4);  // lattice kept at multiples
}

TEST(NavigationGrid, BadPointsAndEmptyKeyframesAreHarmless) {
  NavigationGridBuilder b;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  b.add_keyframe(Eigen::Isometry3d::Identity(), Cloud{});
  EXPECT_EQ(b.grid().size(), 0u);
  EXPECT_THROW(b.mrpt_gridmap_gz(), std::runtime_error);
  b.add_keyframe(Eigen::Isometry3d::Identity(), Cloud{{nan, 0, 0}, {1e9f, 0, 0}});
  EXPECT_EQ(b.stats().keyframes, 0);
  EXPECT_EQ(b.stats().skipped_points, 2);
  GridConfig bad;
  bad.obstacle_min_height_m = 2.0;
  EXPECT_THROW(NavigationGridBuilder{bad}, std::invalid_argument);
}

TEST(NavigationGrid, MrptGridmapBytesDeserialiseToTheSameGrid) {
  Scene scene;
  std::mt19937 rng(5);
  NavigationGridBuilder b;
  b.add_keyframe(pose_at(scene, {0, 0}, 1.0), make_scan(scene, {0, 0}, 1.0, {{4.0, 1.0}}, rng));
  const std::vector<std::uint8_t> gz = b.mrpt_gridmap_gz();
  ASSERT_GT(gz.size(), 2u);
  EXPECT_EQ(gz[0], 0x1f);  // gzip magic
  EXPECT_EQ(gz[1], 0x8b);
  std::vector<std::uint8_t> plain;
  ASSERT_TRUE(mrpt::io::zip::decompress_gz_data_block(gz, plain));
  mrpt::io::CMemoryStream mem;
  mem.assignMemoryNotOwn(plain.data(), plain.size());
  mrpt::maps::COccupancyGridMap2D m;
  auto arch = mrpt::serialization::archiveFrom(mem);
  arch >> m;
  const common::OccupancyGrid g = b.grid();
  EXPECT_EQ(static_cast<int>(m.getSizeX()), g.width);
  EXPECT_EQ(static_cast<int>(m.getSizeY()), g.height);
  EXPECT_LT(m.getPos(4.0, 1.0), 0.35f);  // MRPT keeps P(free): low at the post
}

}  // namespace
}  // namespace orchard::mapping::grid
