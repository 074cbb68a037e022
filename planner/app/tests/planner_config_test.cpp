#include "planner/app/planner_config.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "common/config.hpp"

namespace orchard::planner::app {
namespace {

std::string error_of(const std::string& text) {
  try {
    parse_app_config(text, "planner.yaml");
  } catch (const common::ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(PlannerConfig, ShippedConfigLoadsAndMatchesDefaults) {
  const std::string path = std::string(ORCHARD_SOURCE_DIR) + "/config/planner.yaml";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "no " << path;
  const AppConfig c = load_app_config(path);
  const AppConfig d;
  EXPECT_DOUBLE_EQ(c.planner.smoothing.r_min_m, d.planner.smoothing.r_min_m);
  EXPECT_DOUBLE_EQ(c.planner.cost_map.robot_half_width_m, d.planner.cost_map.robot_half_width_m);
  EXPECT_DOUBLE_EQ(c.planner.speed.cruise_speed_mps, 1.0);
  EXPECT_DOUBLE_EQ(c.datum.latitude_deg, 37.07420);
}

TEST(PlannerConfig, ReadsValuesAndRejectsBadOnes) {
  const AppConfig c = parse_app_config("smoothing:\n  r_min_m: 1.5\ncoverage:\n  turn_policy: bulb\n", "p.yaml");
  EXPECT_DOUBLE_EQ(c.planner.smoothing.r_min_m, 1.5);
  EXPECT_EQ(c.planner.turn_policy, TurnPolicy::kBulb);
  EXPECT_NE(error_of("smoothing:\n  r_min_m: -1\n").find("planner.yaml:2"), std::string::npos);
  EXPECT_NE(error_of("smoothing:\n  r_min_m: -1\n").find("smoothing.r_min_m"), std::string::npos);
  EXPECT_NE(error_of("coverage:\n  turn_policy: spiral\n").find("turn_policy"), std::string::npos);
  EXPECT_NE(error_of("smoothing:\n  rmin: 1\n").find("unknown key"), std::string::npos);
  EXPECT_NE(error_of("speed:\n  accel_mps2: fast\n").find("number"), std::string::npos);
}

TEST(PlannerConfig, ParsePose) {
  const Pose2 p = parse_pose("1.5,-2,0.25", "--start");
  EXPECT_DOUBLE_EQ(p.x_m, 1.5);
  EXPECT_DOUBLE_EQ(p.y_m, -2.0);
  EXPECT_DOUBLE_EQ(p.yaw_rad, 0.25);
  EXPECT_THROW(parse_pose("1,2", "--start"), std::invalid_argument);
  EXPECT_THROW(parse_pose("1,2,x", "--start"), std::invalid_argument);
  EXPECT_THROW(parse_pose("1,2,3,4", "--start"), std::invalid_argument);
}

}  // namespace
}  // namespace orchard::planner::app
