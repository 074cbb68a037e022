#include <gtest/gtest.h>

#include <mrpt/io/CFileGZInputStream.h>
#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/serialization/CArchive.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <numbers>
#include <random>

#include "common/map_server_io.hpp"
#include "mapping/grid/grid_files.hpp"
#include "mapping/grid/navigation_grid.hpp"
#include "tests/support/test_dir.hpp"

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
  EXPECT_THROW(b.save_mrpt_gridmap("/tmp/never.gridmap"), std::runtime_error);
  b.add_keyframe(Eigen::Isometry3d::Identity(), Cloud{{nan, 0, 0}, {1e9f, 0, 0}});
  EXPECT_EQ(b.stats().keyframes, 0);
  EXPECT_EQ(b.stats().skipped_points, 2);
  GridConfig bad;
  bad.obstacle_min_height_m = 2.0;
  EXPECT_THROW(NavigationGridBuilder{bad}, std::invalid_argument);
}

TEST(NavigationGrid, FilesRoundTripThroughMapServerAndMrpt) {
  const test_support::TestDir test_dir;
  Scene scene;
  std::mt19937 rng(5);
  NavigationGridBuilder b;
  b.add_keyframe(pose_at(scene, {0, 0}, 1.0), make_scan(scene, {0, 0}, 1.0, {{4.0, 1.0}}, rng));
  const auto dir = test_dir.path();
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
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace orchard::mapping::grid
