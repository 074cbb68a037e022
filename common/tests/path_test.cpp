#include "common/path.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "common/angles.hpp"

namespace orchard::common {
namespace {

std::vector<Eigen::Vector2d> random_polyline(std::mt19937& rng, int n) {
  std::uniform_real_distribution<double> step(0.05, 0.6), turn(-0.6, 0.6);
  std::vector<Eigen::Vector2d> pts{{0.0, 0.0}};
  double heading = 0.0;
  for (int i = 1; i < n; ++i) {
    heading += turn(rng);
    const double d = step(rng);
    pts.push_back(pts.back() + d * Eigen::Vector2d(std::cos(heading), std::sin(heading)));
  }
  return pts;
}

// Independent reference: closest point over every segment, sign from the segment's normal.
struct BruteForce {
  double distance = std::numeric_limits<double>::infinity();
  double signed_lateral = 0.0;
  double s = 0.0;
};
BruteForce brute_force(const std::vector<Eigen::Vector2d>& pts, const Eigen::Vector2d& p) {
  BruteForce best;
  double s0 = 0.0;
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    const Eigen::Vector2d a = pts[i], b = pts[i + 1];
    const double len = (b - a).norm();
    // Sample the segment finely rather than solving for the foot of the perpendicular.
    for (int k = 0; k <= 2000; ++k) {
      const double t = k / 2000.0;
      const Eigen::Vector2d c = a + t * (b - a);
      const double d = (p - c).norm();
      if (d < best.distance) {
        const Eigen::Vector2d u = (b - a) / len;
        const Eigen::Vector2d w = p - a;
        best.distance = d;
        best.signed_lateral = (u.x() * w.y() - u.y() * w.x()) >= 0.0 ? d : -d;
        best.s = s0 + t * len;
      }
    }
    s0 += len;
  }
  return best;
}

TEST(Path, ProjectionAgreesWithBruteForceOnRandomPolylines) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> offset(-1.5, 1.5);
  for (int trial = 0; trial < 20; ++trial) {
    const auto pts = random_polyline(rng, 25);
    const Path path = Path::from_points(pts, 1.0);
    for (int q = 0; q < 20; ++q) {
      const std::size_t i = std::uniform_int_distribution<std::size_t>(0, pts.size() - 1)(rng);
      const Eigen::Vector2d p = pts[i] + Eigen::Vector2d(offset(rng), offset(rng));
      const PathProjection proj = path.project(p);
      const BruteForce ref = brute_force(pts, p);
      ASSERT_NEAR(std::abs(proj.lateral_error_m), ref.distance, 2e-3);
      if (ref.distance > 0.05) {  // the sign is only meaningful away from the curve
        EXPECT_EQ(proj.lateral_error_m > 0.0, ref.signed_lateral > 0.0)
            << "trial " << trial << " point " << p.transpose();
      }
      // s may legitimately differ at equidistant ties; check the closest points coincide.
      const PathSample at_s = path.at(proj.s_m);
      EXPECT_NEAR((Eigen::Vector2d(at_s.x_m, at_s.y_m) - proj.closest_m).norm(), 0.0, 1e-9);
    }
  }
}

TEST(Path, LeftOfPathIsPositive) {
  const std::vector<Eigen::Vector2d> pts{{0, 0}, {10, 0}};
  const Path path = Path::from_points(pts, 1.0);
  EXPECT_NEAR(path.project({3.0, 0.4}).lateral_error_m, 0.4, 1e-12);
  EXPECT_NEAR(path.project({3.0, -0.4}).lateral_error_m, -0.4, 1e-12);
  const PathProjection pr = path.project({3.0, 0.4});
  EXPECT_NEAR(pr.s_m, 3.0, 1e-12);
  EXPECT_NEAR(pr.heading_error_rad(0.3), 0.3, 1e-12);
}

std::vector<Eigen::Vector2d> circle(double radius, int n, double arc_rad) {
  std::vector<Eigen::Vector2d> pts;
  for (int i = 0; i <= n; ++i) {
    const double a = arc_rad * i / n - kPi / 2;  // start at (0, -R) heading east
    pts.emplace_back(radius * std::cos(a), radius + radius * std::sin(a));
  }
  return pts;
}

TEST(Path, LookAheadByArcLengthOnACircle) {
  const double r = 5.0;
  const Path path = Path::from_points(circle(r, 2000, kPi), 1.0);
  EXPECT_NEAR(path.length_m(), kPi * r, 1e-3);
  for (double s = 0.0; s <= kPi * r; s += 0.37) {
    const PathSample p = path.at(s);
    const double a = s / r - kPi / 2;
    EXPECT_NEAR(p.x_m, r * std::cos(a), 1e-4);
    EXPECT_NEAR(p.y_m, r + r * std::sin(a), 1e-4);
    EXPECT_NEAR(p.curvature_radpm, 1.0 / r, 1e-3);
    EXPECT_NEAR(angle_diff(p.yaw_rad, s / r), 0.0, 1e-3);
  }
  // Clamped beyond the ends.
  EXPECT_DOUBLE_EQ(path.at(-1.0).s_m, 0.0);
  EXPECT_DOUBLE_EQ(path.at(1e6).s_m, path.length_m());
}

TEST(Path, ProjectNearIgnoresTheOtherLegOfAUTurn) {
  // Two parallel legs 3 m apart joined by a semicircle: a point near the return leg but with
  // an s hint on the outbound leg must stay on the outbound leg.
  std::vector<Eigen::Vector2d> pts;
  for (int i = 0; i <= 100; ++i) pts.emplace_back(0.1 * i, 0.0);
  for (int i = 1; i < 30; ++i) {
    const double a = -kPi / 2 + kPi * i / 30;
    pts.emplace_back(10.0 + 1.5 * std::cos(a), 1.5 + 1.5 * std::sin(a));
  }
  for (int i = 0; i <= 100; ++i) pts.emplace_back(10.0 - 0.1 * i, 3.0);
  const Path path = Path::from_points(pts, 1.0);
  const Eigen::Vector2d p(5.0, 1.6);  // slightly closer to the return leg
  EXPECT_GT(path.project(p).s_m, 12.0);
  const PathProjection near = path.project_near(p, 5.0, 2.0, 3.0);
  EXPECT_NEAR(near.s_m, 5.0, 1e-9);
  EXPECT_NEAR(near.lateral_error_m, 1.6, 1e-9);
}

TEST(Path, SegmentsGroupRunsOfEqualKind) {
  std::vector<PathSample> s(6);
  for (int i = 0; i < 6; ++i) s[i].x_m = s[i].s_m = i;
  s[2].kind = s[3].kind = SegmentKind::kHeadlandTurn;
  const auto spans = Path(s).segments();
  ASSERT_EQ(spans.size(), 3u);
  EXPECT_EQ(spans[1].kind, SegmentKind::kHeadlandTurn);
  EXPECT_EQ(spans[1].first, 2u);
  EXPECT_EQ(spans[1].last, 3u);
  EXPECT_EQ(*segment_kind_from_string(to_string(SegmentKind::kTransit)), SegmentKind::kTransit);
  EXPECT_FALSE(segment_kind_from_string("bogus"));
}

TEST(Path, ValidationRejectsBadPaths) {
  std::vector<Eigen::Vector2d> pts{{0, 0}, {0.5, 0}, {1.0, 0}};
  EXPECT_FALSE(validate_path(Path::from_points(pts, 1.0)));
  EXPECT_TRUE(validate_path(Path{}));
  auto nan_path = Path::from_points(pts, 1.0);
  nan_path.mutable_samples()[1].x_m = std::nan("");
  EXPECT_NE(validate_path(nan_path)->find("not finite"), std::string::npos);
  pts.emplace_back(10.0, 0.0);
  EXPECT_NE(validate_path(Path::from_points(pts, 1.0))->find("jump"), std::string::npos);
  PathLimits tiny;
  tiny.max_samples = 2;
  EXPECT_NE(validate_path(Path::from_points(pts, 1.0), tiny)->find("limit"), std::string::npos);
  EXPECT_NE(validate_path(Path::from_points(pts, 9.0))->find("speed"), std::string::npos);
}

}  // namespace
}  // namespace orchard::common
