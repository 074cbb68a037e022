#include "planner/core/bezier.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace orchard::planner {
namespace {

class G2CornerTest : public ::testing::TestWithParam<double> {};

TEST_P(G2CornerTest, CurvatureBoundZeroAtEndsAndContinuousAtJoint) {
  const double deflection = GetParam() * M_PI / 180.0;
  const double kappa_max = 1.0 / 0.9;
  const auto d = g2_min_tangent_length(deflection, kappa_max);
  ASSERT_TRUE(d.has_value());
  const Eigen::Vector2d in(1.0, 0.0), out(std::cos(deflection), std::sin(deflection));
  const G2Corner c = make_g2_corner({2.0, 1.0}, in, out, *d);
  // Dense numerical maximum (independent of the closed form used to size the corner).
  const double k = std::max(c.in.max_abs_curvature(4000), c.out.max_abs_curvature(4000));
  EXPECT_LE(k, kappa_max * (1.0 + 1e-6));
  EXPECT_GE(k, kappa_max * 0.999);  // and the corner is as tight as allowed
  EXPECT_NEAR(c.in.curvature(0.0), 0.0, 1e-9);
  EXPECT_NEAR(c.out.curvature(1.0), 0.0, 1e-9);
  // G1 and G2 at the joint.
  EXPECT_NEAR((c.in.point(1.0) - c.out.point(0.0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(std::remainder(c.in.yaw(1.0) - c.out.yaw(0.0), 2 * M_PI), 0.0, 1e-9);
  EXPECT_NEAR(c.in.curvature(1.0), c.out.curvature(0.0), 1e-9);
  // Tangent to the straights at both ends, heading changed by the deflection.
  EXPECT_NEAR(c.in.yaw(0.0), 0.0, 1e-9);
  EXPECT_NEAR(std::remainder(c.out.yaw(1.0) - deflection, 2 * M_PI), 0.0, 1e-9);
  EXPECT_NEAR((c.in.point(0.0) - Eigen::Vector2d(2.0 - *d, 1.0)).norm(), 0.0, 1e-12);
  // Left turn: positive curvature.
  EXPECT_GT(c.in.curvature(0.5), 0.0);
}

INSTANTIATE_TEST_SUITE_P(Deflections, G2CornerTest, ::testing::Values(5.0, 30.0, 60.0, 90.0, 120.0, 150.0));

TEST(CubicBezier, LengthMatchesPolylineApproximation) {
  CubicBezier b{{Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 2), Eigen::Vector2d(3, -1), Eigen::Vector2d(4, 1)}};
  double poly = 0.0;
  for (int i = 1; i <= 100000; ++i) poly += (b.point(i / 1e5) - b.point((i - 1) / 1e5)).norm();
  EXPECT_NEAR(b.length(), poly, 1e-5);
}

TEST(CubicBezier, CurvatureOfCircleApproximation) {
  // The standard quarter-circle cubic (k = 0.5523) has curvature within about 2.5% of 1/r.
  const double r = 2.0, k = 0.5522847498 * r;
  CubicBezier b{{Eigen::Vector2d(r, 0), Eigen::Vector2d(r, k), Eigen::Vector2d(k, r), Eigen::Vector2d(0, r)}};
  for (double t = 0.0; t <= 1.0; t += 0.1) EXPECT_NEAR(b.curvature(t), 1.0 / r, 0.025 / r);
}

TEST(G2MinTangent, SharpnessBoundHolds) {
  for (double deg : {2.0, 10.0, 45.0, 90.0, 130.0}) {
    const double a = deg * M_PI / 180.0;
    const double d = *g2_min_tangent_length(a, 1.0, 2.0);
    const G2Corner c = make_g2_corner({0, 0}, {1, 0}, {std::cos(a), std::sin(a)}, d);
    double worst = 0.0;
    for (int i = 1; i <= 2000; ++i) {
      const double t0 = (i - 1) / 2000.0, t1 = i / 2000.0;
      const double ds = c.in.length(t0, t1);
      worst = std::max(worst, std::abs(c.in.curvature(t1) - c.in.curvature(t0)) / ds);
    }
    EXPECT_LE(worst, 2.0 * 1.001) << deg;
    EXPECT_LE(c.in.max_abs_curvature(2000), 1.0 + 1e-6) << deg;
  }
}

TEST(G2MinTangent, ReversalIsRejectedAndStraightIsZero) {
  EXPECT_FALSE(g2_min_tangent_length(M_PI, 1.0).has_value());
  EXPECT_DOUBLE_EQ(*g2_min_tangent_length(0.0, 1.0), 0.0);
  // Scales with the radius.
  EXPECT_NEAR(*g2_min_tangent_length(1.0, 0.5) / *g2_min_tangent_length(1.0, 1.0), 2.0, 1e-12);
}

}  // namespace
}  // namespace orchard::planner
