#include "firmware_host/core/path_progress.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace orchard::firmware {
namespace {

// Out along y = 0 for 10 m, a U-turn of radius 1 m, back along y = 2: the two legs lie 2 m
// apart, so a point 1.1 m left of the out leg is nearer the return leg.
common::Path hairpin() {
  std::vector<Eigen::Vector2d> pts;
  for (double x = 0.0; x <= 10.0; x += 0.1) pts.emplace_back(x, 0.0);
  for (double a = -M_PI / 2 + 0.1; a < M_PI / 2; a += 0.1) {
    pts.emplace_back(10.0 + std::cos(a), 1.0 + std::sin(a));
  }
  for (double x = 10.0; x >= 0.0; x -= 0.1) pts.emplace_back(x, 2.0);
  return common::Path::from_points(pts, 1.0);
}

TEST(PathProgress, WithoutAHintTheWholePathIsSearched) {
  const common::Path path = hairpin();
  const Eigen::Vector2d p(5.0, 1.1);
  PathProgress progress;
  const common::PathProjection pr = progress.project(path, p, 1.0, 3.0);
  const common::PathProjection global = path.project(p);
  EXPECT_DOUBLE_EQ(pr.s_m, global.s_m);
  EXPECT_NEAR(pr.closest_m.y(), 2.0, 1e-9);  // the return leg, 0.9 m away
}

TEST(PathProgress, AHintKeepsTheProjectionOnThisLeg) {
  const common::Path path = hairpin();
  PathProgress progress;
  progress.reset(4.8);  // driving the out leg near x = 4.8
  const common::PathProjection pr = progress.project(path, {5.0, 1.1}, 1.0, 3.0);
  EXPECT_NEAR(pr.closest_m.y(), 0.0, 1e-9);
  EXPECT_NEAR(pr.closest_m.x(), 5.0, 1e-9);
  EXPECT_NEAR(pr.lateral_error_m, 1.1, 1e-9);  // left of the path: positive
  // The result is the next hint: a step further on still follows the out leg.
  const common::PathProjection next = progress.project(path, {5.9, 1.1}, 1.0, 3.0);
  EXPECT_NEAR(next.closest_m.y(), 0.0, 1e-9);
  EXPECT_GT(next.s_m, pr.s_m);
}

TEST(PathProgress, RelocaliseAndResetDropTheHint) {
  const common::Path path = hairpin();
  const Eigen::Vector2d p(5.0, 1.1);
  PathProgress progress;
  progress.reset(4.8);
  ASSERT_NEAR(progress.project(path, p, 1.0, 3.0).closest_m.y(), 0.0, 1e-9);
  progress.relocalise();
  EXPECT_NEAR(progress.project(path, p, 1.0, 3.0).closest_m.y(), 2.0, 1e-9);
  progress.reset(4.8);
  ASSERT_NEAR(progress.project(path, p, 1.0, 3.0).closest_m.y(), 0.0, 1e-9);
  progress.reset();  // s 0: no hint
  EXPECT_NEAR(progress.project(path, p, 1.0, 3.0).closest_m.y(), 2.0, 1e-9);
}

}  // namespace
}  // namespace orchard::firmware
