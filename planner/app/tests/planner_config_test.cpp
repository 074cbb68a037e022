#include "planner/app/planner_config.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <utility>

#include "common/config.hpp"
#include "tests/support/shipped_config.hpp"

namespace orchard::planner::app {
namespace {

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
  const AppConfig c = parse_app_config("smoothing:\n  ds_m: 0.1\ncoverage:\n  turn_policy: bulb\n", "p.yaml");
  EXPECT_DOUBLE_EQ(c.planner.smoothing.ds_m, 0.1);
  EXPECT_EQ(c.planner.turn_policy, TurnPolicy::kBulb);
  // Each bad planner.yaml and what its ConfigError must say.
  const std::pair<std::string, std::string> bad[] = {
      {"smoothing:\n  ds_m: -1\n", "planner.yaml:2"},
      {"smoothing:\n  ds_m: -1\n", "smoothing.ds_m"},
      {"robot:\n  half_width_m: 0.3\n", "moved to robot.yaml"},
      {"coverage:\n  turn_policy: spiral\n", "turn_policy"},
      {"smoothing:\n  rmin: 1\n", "unknown key"},
      {"speed:\n  accel_mps2: fast\n", "number"},
  };
  for (const auto& [yaml, said] : bad) {
    std::string message = "(loaded)";
    try {
      (void)parse_app_config(yaml, "planner.yaml");
    } catch (const common::ConfigError& e) {
      message = e.what();
    }
    EXPECT_NE(message.find(said), std::string::npos) << yaml << message;
  }
}

/// Built-in defaults equal the shipped files (planner.yaml + robot.yaml + site.yaml), every
/// field the files set.
TEST(PlannerConfig, DefaultsEqualShippedFiles) {
  const AppConfig a = load_planner_config(description::ConfigFiles{}, {});
  const AppConfig b = load_planner_config(test_support::shipped_config("planner.yaml"), {});
#define SAME(field) EXPECT_EQ(a.field, b.field) << #field
  SAME(planner.cost_map.robot_half_width_m); SAME(planner.cost_map.robot_length_m);
  SAME(planner.cost_map.occupied_threshold); SAME(planner.cost_map.unknown_is_obstacle);
  SAME(planner.cost_map.inflation_margin_m); SAME(planner.cost_map.clearance_weight);
  SAME(planner.cost_map.clearance_decay_m); SAME(planner.astar.use_cost);
  SAME(planner.astar.turn_penalty); SAME(planner.astar.heuristic_weight);
  SAME(planner.field.lane_extension_m); SAME(planner.smoothing.r_min_m); SAME(planner.smoothing.ds_m);
  SAME(planner.smoothing.corner_slack); SAME(planner.smoothing.max_sharpness_radpm2);
  SAME(planner.speed.cruise_speed_mps); SAME(planner.speed.turn_speed_mps);
  SAME(planner.speed.transit_speed_mps); SAME(planner.speed.lateral_accel_mps2);
  SAME(planner.speed.accel_mps2); SAME(planner.speed.decel_mps2); SAME(planner.speed.start_speed_mps);
  SAME(planner.turn_policy); SAME(planner.max_lane_skip); SAME(planner.lead_m);
  SAME(planner.detour_margin_m); SAME(planner.replan_margins_m); SAME(planner.max_lane_trim_m);
  SAME(rows.occupied_threshold); SAME(rows.min_row_length_m); SAME(rows.max_row_width_m);
  SAME(rows.max_row_gap_m); SAME(rows.min_bin_fraction);
  SAME(datum.latitude_deg); SAME(datum.longitude_deg); SAME(datum.height_m); SAME(field_file);
  SAME(service.lcm_url); SAME(service.republish_period_s);
  SAME(map_datum.convert); SAME(map_datum.tolerance_m);
#undef SAME
  const AppConfig set = load_planner_config(description::ConfigFiles{},
                                            {"robot.footprint.r_min_m=1.5", "coverage.lead_m=2"});
  EXPECT_DOUBLE_EQ(set.planner.smoothing.r_min_m, 1.5);
  EXPECT_DOUBLE_EQ(set.planner.lead_m, 2.0);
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
