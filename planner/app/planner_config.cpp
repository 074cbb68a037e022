#include "planner/app/planner_config.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "common/config.hpp"

namespace orchard::planner::app {
namespace {

using common::ConfigReader;

void read_robot_and_map(const ConfigReader& cfg, CostMapConfig& c) {  // footprint: robot.yaml
  cfg.read("cost_map.occupied_threshold", c.occupied_threshold, 1, 100);
  cfg.read("cost_map.unknown_is_obstacle", c.unknown_is_obstacle);
  cfg.read("cost_map.inflation_margin_m", c.inflation_margin_m, 0.0, 10.0);
  cfg.read("cost_map.clearance_weight", c.clearance_weight, 0.0, 100.0);
  cfg.read("cost_map.clearance_decay_m", c.clearance_decay_m, 0.01, 100.0);
}

void read_search_and_smoothing(const ConfigReader& cfg, PlannerConfig& p) {
  cfg.read("astar.use_clearance_cost", p.astar.use_cost);
  cfg.read("astar.turn_penalty", p.astar.turn_penalty, 0.0, 100.0);
  cfg.read("astar.heuristic_weight", p.astar.heuristic_weight, 1.0, 10.0);
  cfg.read("field.lane_extension_m", p.field.lane_extension_m, 0.0, 50.0);
  // smoothing.r_min_m: robot.yaml footprint.r_min_m
  cfg.read("smoothing.ds_m", p.smoothing.ds_m, 0.005, 1.0);
  cfg.read("smoothing.corner_slack", p.smoothing.corner_slack, 1.0, 10.0);
  cfg.read("smoothing.max_sharpness_radpm2", p.smoothing.max_sharpness_radpm2, 0.0, 1000.0);
  cfg.read("speed.cruise_speed_mps", p.speed.cruise_speed_mps, 0.01, 5.0);
  cfg.read("speed.turn_speed_mps", p.speed.turn_speed_mps, 0.01, 5.0);
  cfg.read("speed.transit_speed_mps", p.speed.transit_speed_mps, 0.01, 5.0);
  cfg.read("speed.lateral_accel_mps2", p.speed.lateral_accel_mps2, 0.01, 20.0);
  cfg.read("speed.accel_mps2", p.speed.accel_mps2, 0.01, 20.0);
  cfg.read("speed.decel_mps2", p.speed.decel_mps2, 0.01, 20.0);
  cfg.read("speed.start_speed_mps", p.speed.start_speed_mps, 0.0, 5.0);
}

void read_coverage(const ConfigReader& cfg, PlannerConfig& p) {
  std::string policy = "auto";
  cfg.read("coverage.turn_policy", policy);
  if (policy == "auto") p.turn_policy = TurnPolicy::kAuto;
  else if (policy == "u_turn") p.turn_policy = TurnPolicy::kUTurn;
  else if (policy == "skip") p.turn_policy = TurnPolicy::kSkip;
  else if (policy == "bulb") p.turn_policy = TurnPolicy::kBulb;
  else cfg.fail("coverage.turn_policy", "expected auto, u_turn, skip or bulb, got '" + policy + "'");
  cfg.read("coverage.max_lane_skip", p.max_lane_skip, 1, 20);
  cfg.read("coverage.lead_m", p.lead_m, 0.0, 50.0);
  cfg.read("coverage.detour_margin_m", p.detour_margin_m, 0.05, 50.0);
  cfg.read("coverage.max_lane_trim_m", p.max_lane_trim_m, 0.0, 1000.0);
  cfg.read_list("coverage.replan_margins_m", p.replan_margins_m);
  for (double m : p.replan_margins_m) {
    if (!(m >= 0.0 && m < 10.0)) cfg.fail("coverage.replan_margins_m", "margins must be in [0, 10) m");
  }
}

void read_planner(const ConfigReader& cfg, AppConfig& a) {
  read_robot_and_map(cfg, a.planner.cost_map);
  read_search_and_smoothing(cfg, a.planner);
  read_coverage(cfg, a.planner);
  cfg.read("rows.occupied_threshold", a.rows.occupied_threshold, 1, 100);
  cfg.read("rows.min_row_length_m", a.rows.min_row_length_m, 0.1, 10000.0);
  cfg.read("rows.max_row_width_m", a.rows.max_row_width_m, 0.01, 100.0);
  cfg.read("rows.max_row_gap_m", a.rows.max_row_gap_m, 0.01, 1000.0);
  cfg.read("rows.min_bin_fraction", a.rows.min_bin_fraction, 0.0, 1.0);
  // datum: site.yaml; a map stating another datum is converted or refused:
  cfg.read("map_datum.convert", a.map_datum.convert);
  cfg.read("map_datum.tolerance_m", a.map_datum.tolerance_m, 0.0, 1000.0);
  cfg.read("service.lcm_url", a.service.lcm_url);
  cfg.read("service.republish_period_s", a.service.republish_period_s, 0.0, 3600.0);
  cfg.read("security.key_file", a.service.key_file);
  cfg.read("security.window_s", a.service.signature_window_s, 0.01, 60.0);
}

void finish(AppConfig& a, const std::string& source) {
  try {
    validate(a.planner);
  } catch (const std::invalid_argument& e) {
    throw common::ConfigError(source + ": " + e.what());
  }
}

}  // namespace

void apply_description(const description::Description& d, AppConfig& a) {
  a.planner.cost_map.robot_half_width_m = d.robot.half_width_m();
  a.planner.cost_map.robot_length_m = d.robot.length_m;
  a.planner.smoothing.r_min_m = d.robot.r_min_m;
  a.datum = d.site.datum;
  a.field_file = d.site.field_file;
}

AppConfig load_planner_config(const description::ConfigFiles& files,
                              const std::vector<std::string>& overrides) {
  AppConfig a;
  apply_description(description::load_description(files.description, overrides), a);
  description::read_file_and_overrides(files.config, description::split_overrides(overrides).own,
                                       a, read_planner);
  finish(a, files.config.empty() ? "planner" : files.config);
  return a;
}

AppConfig load_app_config(const std::string& path) {
  return load_planner_config(description::ConfigFiles{path, {}}, {});
}

AppConfig parse_app_config(const std::string& text, const std::string& source_name) {
  AppConfig a;
  apply_description(description::Description{}, a);
  const ConfigReader r = ConfigReader::from_string(text, source_name);
  read_planner(r, a);
  description::reject_unknown(r);
  finish(a, source_name);
  return a;
}

Pose2 parse_pose(const std::string& text, const std::string& what) {
  std::istringstream is(text);
  Pose2 p;
  char c1 = 0, c2 = 0;
  if (!(is >> p.x_m >> c1 >> p.y_m >> c2 >> p.yaw_rad) || c1 != ',' || c2 != ',' || !is.eof() ||
      !std::isfinite(p.x_m) || !std::isfinite(p.y_m) || !std::isfinite(p.yaw_rad)) {
    throw std::invalid_argument(what + ": expected x,y,yaw (m, m, rad), got '" + text + "'");
  }
  return p;
}

}  // namespace orchard::planner::app
