#include "common/angles.hpp"

#include <gtest/gtest.h>

#include <random>

#include "common/se2.hpp"

namespace orchard::common {
namespace {

TEST(Angles, WrapStaysInHalfOpenInterval) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-50.0, 50.0);
  for (int i = 0; i < 10000; ++i) {
    const double a = u(rng);
    const double w = wrap_angle(a);
    EXPECT_GT(w, -kPi);
    EXPECT_LE(w, kPi);
    EXPECT_NEAR(std::sin(w), std::sin(a), 1e-9);
    EXPECT_NEAR(std::cos(w), std::cos(a), 1e-9);
  }
  EXPECT_DOUBLE_EQ(wrap_angle(-kPi), kPi);
}

TEST(Angles, HeadingAndYawAreMirrorImages) {
  EXPECT_NEAR(heading_deg_to_enu_yaw(0.0), kPi / 2, 1e-12);    // north
  EXPECT_NEAR(heading_deg_to_enu_yaw(90.0), 0.0, 1e-12);       // east
  EXPECT_NEAR(heading_deg_to_enu_yaw(180.0), -kPi / 2, 1e-12); // south
  for (double h = 0.0; h < 360.0; h += 7.3) {
    EXPECT_NEAR(enu_yaw_to_heading_deg(heading_deg_to_enu_yaw(h)), h, 1e-9);
  }
}

TEST(Se2, ComposeWithInverseIsIdentity) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-10.0, 10.0);
  for (int i = 0; i < 100; ++i) {
    const Se2 a{u(rng), u(rng), u(rng)};
    const Se2 id = a * a.inverse();
    EXPECT_NEAR(id.x_m, 0.0, 1e-9);
    EXPECT_NEAR(id.y_m, 0.0, 1e-9);
    EXPECT_NEAR(id.yaw_rad, 0.0, 1e-9);
    const Eigen::Vector2d p(u(rng), u(rng));
    const Eigen::Vector2d back = a.inverse().apply(a.apply(p));
    EXPECT_NEAR((back - p).norm(), 0.0, 1e-9);
  }
}

}  // namespace
}  // namespace orchard::common
