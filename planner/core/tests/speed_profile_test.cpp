#include "planner/core/speed_profile.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace orchard::planner {
namespace {

TEST(SpeedProfile, RespectsLateralAccelerationAccelerationAndStops) {
  std::vector<common::PathSample> s(400);
  for (std::size_t i = 0; i < s.size(); ++i) {
    s[i].s_m = 0.05 * i;
    s[i].curvature_radpm = (i > 150 && i < 250) ? 1.0 : 0.0;
    s[i].kind = (i > 150 && i < 250) ? common::SegmentKind::kHeadlandTurn : common::SegmentKind::kRow;
  }
  const SpeedProfileConfig c{.cruise_speed_mps = 1.0, .turn_speed_mps = 0.8, .lateral_accel_mps2 = 0.25,
                             .accel_mps2 = 0.5, .decel_mps2 = 0.4};
  apply_speed_profile(s, c);
  EXPECT_DOUBLE_EQ(s.back().speed_mps, 0.0);
  EXPECT_LE(s.front().speed_mps, c.start_speed_mps);
  for (std::size_t i = 0; i < s.size(); ++i) {
    EXPECT_LE(s[i].speed_mps, c.cruise_speed_mps + 1e-12);
    if (s[i].curvature_radpm > 0) {
      EXPECT_LE(s[i].speed_mps * s[i].speed_mps * s[i].curvature_radpm, c.lateral_accel_mps2 + 1e-9);
    }
    if (i == 0) continue;
    const double ds = s[i].s_m - s[i - 1].s_m;
    const double dv2 = s[i].speed_mps * s[i].speed_mps - s[i - 1].speed_mps * s[i - 1].speed_mps;
    EXPECT_LE(dv2, 2 * c.accel_mps2 * ds + 1e-9);
    EXPECT_GE(dv2, -2 * c.decel_mps2 * ds - 1e-9);
  }
  EXPECT_NEAR(s[200].speed_mps, 0.5, 1e-9);  // sqrt(0.25 / 1)
  EXPECT_NEAR(s[120].speed_mps, 1.0, 1e-9);  // cruise between start and turn
}

TEST(SpeedProfile, BadConfigThrows) {
  SpeedProfileConfig c;
  c.accel_mps2 = 0.0;
  EXPECT_THROW(validate(c), std::invalid_argument);
}

}  // namespace
}  // namespace orchard::planner
