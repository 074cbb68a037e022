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


/// Ground rings out to `ground_to` (z = -1 in the sensor frame, the sensor 1 m up), a row of
/// canopy across +x at x = 6.05 (y in [-3, 3], 0.6-2.0 m up: it hides the ground behind it), and
/// beyond it the points `beyond` adds.
template <class Beyond>
Cloud behind_a_row(double ground_to, Beyond beyond) {
  Cloud c;
  for (double r = 1.0; r < ground_to; r += 0.1) {
    for (int k = 0; k < 720; ++k) {
      const double a = k * std::numbers::pi / 360.0;
      const double x = r * std::cos(a), y = r * std::sin(a);
      if (x > 5.9 && std::abs(y) < 3.0) continue;  // the row hides it
      c.emplace_back(static_cast<float>(x), static_cast<float>(y), -1.0f);
    }
  }
  for (double y = -3.0; y <= 3.0; y += 0.05) {
    for (double z = 0.6; z <= 2.0; z += 0.1) {
      c.emplace_back(6.05f, static_cast<float>(y), static_cast<float>(z - 1.0));
    }
  }
  beyond(c);
  return c;
}

// A tree crown 2.0-3.5 m above the ground, 20 m away behind a row that hides the ground under
// it: the seed grade alone (0.12 x 20 m = 2.4 m) would take the crown's underside for ground
// and its lower part for an obstacle. Grown from the robot, the ground may rise by
// ground_unseen_slope per metre of hidden ground (0.05 x 14 m + 0.2 x 1 m = 0.9 m < 2.0 m), so
// the crown stays above the band. Allowing 1 m per hidden metre shows the rule decides it.
TEST(NavigationGrid, CrownBeyondHiddenGroundIsNoObstacle) {
  const Cloud scan = behind_a_row(5.5, [](Cloud& c) {
    for (double x = 19.0; x < 21.0; x += 0.05) {
      for (double y = -1.0; y < 1.0; y += 0.05) {
        for (double z = 2.0; z < 3.5; z += 0.1) {
          c.emplace_back(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z - 1.0));
        }
      }
    }
  });
  for (const double unseen : {0.05, 1.0}) {
    GridConfig cfg;
    cfg.ground_unseen_slope = unseen;
    NavigationGridBuilder b(cfg);
    b.add_keyframe(pose_at(Scene{}, {0, 0}, 1.0), scan);
    const common::OccupancyGrid g = b.grid();
    int crown = 0;
    for (double x = 19.05; x < 21.0; x += 0.1) crown += cell_at(g, x, 0.05) == kOcc;
    EXPECT_EQ(crown > 0, unseen > 0.5) << "unseen slope " << unseen << ": " << crown;
    EXPECT_EQ(cell_at(g, 6.05, 0.05), kOcc);  // the row itself
  }
}

// Ground seen again beyond the row, 12-14 m out (6 m of hidden ground before it): raised by
// 0.3 m it lies within 0.2 x 1 m + 0.05 x 6 m of the ground before the row and is ground (no
// obstacle); raised by 1.2 m it is not ground, and its returns stand 1.2 m above the ground
// carried over the row: obstacles.
TEST(NavigationGrid, GroundSeenAgainBeyondARowMayRiseByTheUnseenGrade) {
  for (const double rise : {0.3, 1.2}) {
    const Cloud scan = behind_a_row(5.5, [rise](Cloud& c) {
      for (double x = 12.0; x < 14.0; x += 0.05) {
        for (double y = -1.0; y < 1.0; y += 0.05) {
          c.emplace_back(static_cast<float>(x), static_cast<float>(y),
                         static_cast<float>(-1.0 + rise));
        }
      }
    });
    NavigationGridBuilder b;
    b.add_keyframe(pose_at(Scene{}, {0, 0}, 1.0), scan);
    const common::OccupancyGrid g = b.grid();
    int occupied = 0;
    for (double x = 12.05; x < 14.0; x += 0.1) occupied += cell_at(g, x, 0.05) == kOcc;
    EXPECT_EQ(occupied > 10, rise > 1.0) << "rise " << rise << ": " << occupied;
  }
}

/// A wall 2 m wide across +x at x = 5.05 (y in [-1, 1]) and a post 0.08 m wide at (4.05, 3),
/// both 0.3-1.5 m up, ground out to x = 3.9 (none seen behind them).
Cloud wall_and_post() {
  Cloud c;
  for (double x = 1.0; x < 3.9; x += 0.1) {
    for (double y = -4.0; y < 4.0; y += 0.1) c.emplace_back(static_cast<float>(x), static_cast<float>(y), -1.0f);
  }
  for (double z = 0.3; z <= 1.5; z += 0.1) {
    for (double y = -1.0; y <= 1.0; y += 0.02) {
      c.emplace_back(5.05f, static_cast<float>(y), static_cast<float>(z - 1.0));
    }
    for (double y = 2.96; y <= 3.04; y += 0.02) {
      c.emplace_back(4.05f, static_cast<float>(y), static_cast<float>(z - 1.0));
    }
  }
  return c;
}

// occlusion_fill_m: the unknown cells up to 0.6 m behind the wall along the rays become
// obstacles, not those further; occlusion_min_width_m 0.3: the 0.08 m post (3-4 bins of
// 0.25 deg at 5 m) casts none (the cell 0.37 m behind it along its ray stays unknown), with 0
// it does.
TEST(NavigationGrid, OcclusionFillMarksTheUnseenDepthBehindWideOccluders) {
  for (const double min_width : {0.3, 0.0}) {
    GridConfig cfg;
    cfg.occlusion_fill_m = 0.6;
    cfg.occlusion_min_width_m = min_width;
    cfg.fill_enclosed_m = 0.0;
    NavigationGridBuilder b(cfg);
    b.add_keyframe(pose_at(Scene{}, {0, 0}, 1.0), wall_and_post());
    const common::OccupancyGrid g = b.grid();
    EXPECT_EQ(cell_at(g, 5.05, 0.05), kOcc);
    EXPECT_EQ(cell_at(g, 5.35, 0.05), kOcc);
    EXPECT_EQ(cell_at(g, 5.55, 0.05), kOcc);      // 0.55 m behind
    EXPECT_EQ(cell_at(g, 5.85, 0.05), kUnknown);  // 0.85 m behind
    EXPECT_EQ(cell_at(g, 4.35, 3.25), min_width > 0.0 ? kUnknown : kOcc) << min_width;
    EXPECT_GT(b.stats().occlusion_rays, 0);
  }
}

// A cell behind the wall that a later keyframe sees free is free: the fill takes only what no
// ray ever reached.
TEST(NavigationGrid, OcclusionFillLeavesCellsSeenFreeFromElsewhere) {
  GridConfig cfg;
  cfg.occlusion_fill_m = 0.6;
  cfg.occlusion_min_width_m = 0.3;
  NavigationGridBuilder b(cfg);
  b.add_keyframe(pose_at(Scene{}, {0, 0}, 1.0), wall_and_post());
  ASSERT_EQ(cell_at(b.grid(), 5.45, 0.85), kOcc);
  // From (8, 0.85), beyond the wall, ground returns back towards it along y = 0.85.
  Cloud back;
  for (double x = 5.2; x < 7.5; x += 0.05) {
    back.emplace_back(static_cast<float>(x - 8.0), 0.0f, -1.0f);
  }
  for (int i = 0; i < 3; ++i) b.add_keyframe(pose_at(Scene{}, {8.0, 0.85}, 1.0), back);
  EXPECT_EQ(cell_at(b.grid(), 5.45, 0.85), kFree);
  EXPECT_EQ(cell_at(b.grid(), 5.45, 0.05), kOcc);
}

// The band's floor (0.3 m) against the vineyard's grass: a tuft of radius 0.2 m centred 0.04 m
// up (0.2 radius, as tools/vineyard places them) tops out at 0.24 m and is no obstacle; a
// trunk 0.7 m tall beside it is.
TEST(NavigationGrid, GrassTuftsStayBelowTheBandTrunksDoNot) {
  Cloud c;
  for (double x = 1.0; x < 8.0; x += 0.1) {
    for (double y = -2.0; y < 2.0; y += 0.1) c.emplace_back(static_cast<float>(x), static_cast<float>(y), -1.0f);
  }
  for (int i = 0; i < 400; ++i) {  // the tuft's upper half, seen from the sensor's side
    const double a = i * 2 * std::numbers::pi / 400, e = (i % 20) * std::numbers::pi / 40;
    c.emplace_back(static_cast<float>(4.05 + 0.2 * std::cos(a) * std::cos(e)),
                   static_cast<float>(1.05 + 0.2 * std::sin(a) * std::cos(e)),
                   static_cast<float>(-1.0 + 0.04 + 0.2 * std::sin(e)));
  }
  for (double z = 0.0; z <= 0.7; z += 0.05) {  // the trunk's face, 0.08 m wide
    for (double y = -1.09; y <= -1.01; y += 0.01) {
      c.emplace_back(4.05f, static_cast<float>(y), static_cast<float>(z - 1.0));
    }
  }
  const GridConfig defaults;
  EXPECT_DOUBLE_EQ(defaults.obstacle_min_height_m, 0.3);
  NavigationGridBuilder b;
  b.add_keyframe(pose_at(Scene{}, {0, 0}, 1.0), c);
  const common::OccupancyGrid g = b.grid();
  for (double x = 3.85; x < 4.3; x += 0.1) {
    for (double y = 0.85; y < 1.3; y += 0.1) EXPECT_NE(cell_at(g, x, y), kOcc) << x << " " << y;
  }
  EXPECT_EQ(cell_at(g, 4.05, -1.05), kOcc);
}

// The default weight 6 against the log-odds arithmetic: one hit (6 l) then 4 passes (-4 l)
// leaves 2 l, above the occupied threshold l = logit(0.65); 6 passes leave 0 (P = 0.5).
TEST(NavigationGrid, DefaultEvidenceWeightKeepsAHitThroughFourPasses) {
  EXPECT_DOUBLE_EQ(GridConfig{}.occupied_evidence_weight, 6.0);
  for (const int passes : {4, 6}) {
    NavigationGridBuilder b;
    const Eigen::Isometry3d T = pose_at(Scene{}, {0, 0}, 1.0);
    b.add_keyframe(T, line_scan(true));
    for (int i = 0; i < passes; ++i) b.add_keyframe(T, line_scan(false));
    EXPECT_EQ(cell_at(b.grid(), 5.05, 0.05) == kOcc, passes == 4) << passes << " passes";
  }
}

/// Two walls across +x, 2 m wide (y in [-1, 1]), 0.3-1.5 m up, at x = 5.05 and x = 5.05 + gap:
/// the first seen from the origin, the second from (12, 0); the inside seen by neither.
std::pair<Cloud, Cloud> two_walls(double gap) {
  Cloud near, far;
  for (double z = 0.3; z <= 1.5; z += 0.1) {
    for (double y = -1.0; y <= 1.0; y += 0.02) {
      near.emplace_back(5.05f, static_cast<float>(y), static_cast<float>(z - 1.0));
      far.emplace_back(static_cast<float>(5.05 + gap - 12.0), static_cast<float>(y),
                       static_cast<float>(z - 1.0));
    }
  }
  for (double r = 1.0; r < 4.5; r += 0.1) {
    for (double y = -3.0; y < 3.0; y += 0.1) {
      near.emplace_back(static_cast<float>(r), static_cast<float>(y), -1.0f);
      far.emplace_back(static_cast<float>(-r), static_cast<float>(y), -1.0f);
    }
  }
  return {near, far};
}

// fill_enclosed_m 0.8: an unknown cell with a wall within 8 cells on both sides along x is an
// obstacle. Walls 1.4 m apart (cells 5.0-5.1 and 6.4-6.5): the cell 5.7-5.8 is 7 cells from
// each and filled; 5.2-5.3 is 12 cells from the far wall and stays unknown. Walls 1.8 m apart:
// the cell 5.9-6.0 is 9 cells from each, unknown.
TEST(NavigationGrid, FillEnclosedClosesInsidesWithinItsDistanceOfBothFaces) {
  EXPECT_DOUBLE_EQ(GridConfig{}.fill_enclosed_m, 0.8);
  for (const double gap : {1.4, 1.8}) {
    GridConfig cfg;
    cfg.occlusion_fill_m = 0.0;
    NavigationGridBuilder b(cfg);
    const auto [near, far] = two_walls(gap);
    b.add_keyframe(pose_at(Scene{}, {0, 0}, 1.0), near);
    b.add_keyframe(pose_at(Scene{}, {12, 0}, 1.0), far);
    const common::OccupancyGrid g = b.grid();
    ASSERT_EQ(cell_at(g, 5.05, 0.05), kOcc);
    ASSERT_EQ(cell_at(g, 5.05 + gap, 0.05), kOcc);
    EXPECT_EQ(cell_at(g, 5.02 + 0.5 * gap, 0.05), gap < 1.6 ? kOcc : kUnknown) << gap;
    EXPECT_EQ(cell_at(g, 5.25, 0.05), kUnknown) << gap;
  }
}

}  // namespace
}  // namespace orchard::mapping::grid
