#include "tools/replay/replay_config.hpp"

#include <limits>

#include "common/config.hpp"

namespace orchard::replay {
namespace {

using common::ConfigReader;
constexpr double kInf = std::numeric_limits<double>::infinity();

void read_identify(const ConfigReader& r, IdentifyConfig& c) {
  r.read("identify.resample_dt_s", c.resample_dt_s, 1e-4, 0.05);
  r.read("identify.max_delay_s", c.max_delay_s, 0.0, 2.0);
  r.read("identify.max_lag_s", c.max_lag_s, 0.0, 10.0);
  r.read("identify.min_speed_mps", c.min_speed_mps, 0.0, 5.0);
  r.read("identify.max_align_offset_s", c.max_align_offset_s, 0.0, 1.0);
  r.read("identify.max_evaluations", c.max_evaluations, 10, 100000);
  r.read("identify.shared_delay", c.shared_delay);
}

void read_resim(const ConfigReader& r, ResimConfig& c) {
  r.read("resim.rate_hz", c.rate_hz, 0.0, 1000.0);
  r.read("resim.chassis_feedback_hz", c.chassis_feedback_hz, 1.0, 1000.0);
  r.read("resim.timeout_factor", c.timeout_factor, 1.0, 100.0);
  r.read("resim.noise_seeds", c.noise_seeds, 1, 1000);
  r.read("resim.seed", c.seed);
  ObjectiveWeights& w = c.weights;
  r.read("objective.row_mean", w.row_mean, 0.0, kInf);
  r.read("objective.row_max", w.row_max, 0.0, kInf);
  r.read("objective.turn_mean", w.turn_mean, 0.0, kInf);
  r.read("objective.turn_max", w.turn_max, 0.0, kInf);
  r.read("objective.time_per_s", w.time_per_s, 0.0, kInf);
  r.read("objective.unfinished_m", w.unfinished_m, 0.0, kInf);
  sim::VehiclePlantConfig& p = c.plant;
  r.read("plant.track_width_m", p.track_width_m, 0.05, 5.0);
  r.read("plant.max_speed_mps", p.max_speed_mps, 0.01, 20.0);
  r.read("plant.max_yaw_rate_radps", p.max_yaw_rate_radps, 0.01, 20.0);
  r.read("plant.seed", p.seed);
  firmware::ControllerConfig& k = c.controller;
  r.read("controller.max_speed_mps", k.speed.max_speed_mps, 0.01, 20.0);
  r.read("controller.max_omega_radps", k.speed.max_omega_radps, 0.01, 20.0);
  r.read("controller.accel_mps2", k.speed.accel_mps2, 0.01, 20.0);
  r.read("controller.decel_mps2", k.speed.decel_mps2, 0.01, 20.0);
  r.read("controller.lookahead_min_m", k.pure_pursuit.lookahead_min_m, 0.0, 50.0);
  r.read("controller.lookahead_max_m", k.pure_pursuit.lookahead_max_m, 0.0, 50.0);
  r.read("controller.goal_tolerance_m", k.goal_tolerance_m, 0.0, 10.0);
  r.read("controller.max_lateral_error_m", k.safety.max_lateral_error_m, 0.0, 100.0);
  r.read("controller.antenna.primary_x_m", k.antenna.primary_x_m, -10.0, 10.0);
  r.read("controller.antenna.primary_y_m", k.antenna.primary_y_m, -10.0, 10.0);
  c.receiver.primary_antenna_base_m.x() = k.antenna.primary_x_m;
  c.receiver.primary_antenna_base_m.y() = k.antenna.primary_y_m;
  c.receiver.secondary_antenna_base_m.x() = k.antenna.primary_x_m + 1.0;
  c.receiver.secondary_antenna_base_m.y() = k.antenna.primary_y_m;
}

void read_list_checked(const ConfigReader& r, const std::string& key, std::vector<double>& v,
                       double lo, double hi) {
  r.read_list(key, v);
  if (v.empty()) r.fail(key, "must list at least one value");
  for (double x : v) {
    if (!(x >= lo && x <= hi)) {
      r.fail(key, "value " + std::to_string(x) + " is outside [" + std::to_string(lo) + ", " +
                      std::to_string(hi) + "]");
    }
  }
}

void read_sweep(const ConfigReader& r, ReplayConfig& c) {
  read_list_checked(r, "sweep.lookahead_base_m", c.grid.lookahead_base_m, 0.05, 20.0);
  read_list_checked(r, "sweep.lookahead_gain_s", c.grid.lookahead_gain_s, 0.0, 20.0);
  read_list_checked(r, "sweep.integral_gain", c.grid.integral_gain, 0.0, 20.0);
  read_list_checked(r, "sweep.lateral_accel_max_mps2", c.grid.lateral_accel_max_mps2, 0.01, 20.0);
  read_list_checked(r, "sweep.lookahead_curvature_ratio", c.grid.lookahead_curvature_ratio, 0.0,
                    10.0);
  // The new modes: swept only when listed.
  std::vector<std::string> laws;
  r.read_list("sweep.control_law", laws);
  for (const std::string& name : laws) {
    const auto law = firmware::tracking_law_from_string(name);
    if (!law) r.fail("sweep.control_law", "expected lqr or pure_pursuit, got '" + name + "'");
    c.grid.law.push_back(*law);
  }
  const auto optional_list = [&](const char* key, std::vector<double>& v, double lo, double hi) {
    if (r.has(key)) read_list_checked(r, key, v, lo, hi);
  };
  optional_list("sweep.lqr_weight_lateral", c.grid.lqr_weight_lateral, 1e-6, 1e9);
  optional_list("sweep.lqr_weight_heading", c.grid.lqr_weight_heading, 0.0, 1e9);
  optional_list("sweep.lqr_weight_omega", c.grid.lqr_weight_omega, 1e-6, 1e9);
  optional_list("sweep.lqr_weight_integral", c.grid.lqr_weight_integral, 0.0, 1e9);
  optional_list("sweep.estimator_yaw_noise_rad2pm", c.grid.estimator_yaw_noise_rad2pm, 0.0, 1.0);
  optional_list("sweep.estimator_lateral_noise_m2pm", c.grid.estimator_lateral_noise_m2pm, 0.0,
                1.0);
  r.read("sweep.refine", c.sweep.refine);
  r.read("sweep.refine_evaluations", c.sweep.refine_evaluations, 0, 10000);
  std::string method = method_name(c.sweep.refine_method);
  r.read("sweep.refine_method", method);
  try {
    c.sweep.refine_method = parse_method(method);
  } catch (const std::invalid_argument& e) {
    throw common::ConfigError(r.source() + ": replay.sweep.refine_method: " + e.what());
  }
  r.read("baseline.from_log", c.baseline_from_log);
  r.read("baseline.lookahead_base_m", c.baseline.lookahead_base_m, 0.05, 20.0);
  r.read("baseline.lookahead_gain_s", c.baseline.lookahead_gain_s, 0.0, 20.0);
  r.read("baseline.integral_gain", c.baseline.integral_gain, 0.0, 20.0);
  r.read("baseline.lateral_accel_max_mps2", c.baseline.lateral_accel_max_mps2, 0.01, 20.0);
  r.read("baseline.lookahead_curvature_ratio", c.baseline.lookahead_curvature_ratio, 0.0, 10.0);
}

}  // namespace

ReplayConfig load_replay_config(const std::string& path) {
  ReplayConfig c;
  if (path.empty()) return c;
  const ConfigReader root = ConfigReader::from_file(path);
  const ConfigReader r = root.section("replay");
  read_identify(r, c.identify);
  read_resim(r, c.resim);
  read_sweep(r, c);
  const auto unused = root.unused_keys();
  if (!unused.empty()) {
    std::string all;
    for (const auto& u : unused) all += (all.empty() ? "" : ", ") + u;
    throw common::ConfigError(path + ": unknown keys (misspelt?): " + all);
  }
  return c;
}

}  // namespace orchard::replay
