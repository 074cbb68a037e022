#include "tools/replay/replay_config.hpp"

#include <limits>

#include "common/config.hpp"
#include "firmware_host/app/controller_config.hpp"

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
  sim::VehiclePlantConfig& p = c.plant;  // track width, max speed: robot.yaml
  r.read("plant.max_yaw_rate_radps", p.max_yaw_rate_radps, 0.01, 20.0);
  r.read("plant.seed", p.seed);
  firmware::ControllerConfig& k = c.controller;  // limits and antenna: robot.yaml
  r.read("controller.lookahead_min_m", k.pure_pursuit.lookahead_min_m, 0.0, 50.0);
  r.read("controller.lookahead_max_m", k.pure_pursuit.lookahead_max_m, 0.0, 50.0);
  r.read("controller.goal_tolerance_m", k.goal_tolerance_m, 0.0, 10.0);
  r.read("controller.max_lateral_error_m", k.safety.max_lateral_error_m, 0.0, 100.0);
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

// The pure-pursuit gains a sweep lists (sweep.KEY) and a baseline gives (baseline.KEY), each
// with the range orchard-controller accepts for it.
struct Gain {
  const char* key;
  std::vector<double> SweepGrid::*grid;
  double GainSet::*baseline;
  double min, max;
};
constexpr Gain kGains[] = {
    {"lookahead_base_m", &SweepGrid::lookahead_base_m, &GainSet::lookahead_base_m, 0.05, 20.0},
    {"lookahead_gain_s", &SweepGrid::lookahead_gain_s, &GainSet::lookahead_gain_s, 0.0, 20.0},
    {"integral_gain", &SweepGrid::integral_gain, &GainSet::integral_gain, 0.0, 20.0},
    {"lateral_accel_max_mps2", &SweepGrid::lateral_accel_max_mps2,
     &GainSet::lateral_accel_max_mps2, 0.01, 20.0},
    {"lookahead_curvature_ratio", &SweepGrid::lookahead_curvature_ratio,
     &GainSet::lookahead_curvature_ratio, 0.0, 10.0},
};

void read_sweep(const ConfigReader& r, ReplayConfig& c) {
  for (const Gain& g : kGains) {
    read_list_checked(r, std::string("sweep.") + g.key, c.grid.*g.grid, g.min, g.max);
  }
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
  for (const Gain& g : kGains) {
    r.read(std::string("baseline.") + g.key, c.baseline.*g.baseline, g.min, g.max);
  }
}

void read_replay(const ConfigReader& root, ReplayConfig& c) {
  const ConfigReader r = root.section("replay");
  read_identify(r, c.identify);
  read_resim(r, c.resim);
  read_sweep(r, c);
}

}  // namespace

void apply_description(const description::Description& d, ReplayConfig& c) {
  ResimConfig& rc = c.resim;
  rc.plant.track_width_m = d.robot.track_width_m;
  rc.plant.max_speed_mps = d.robot.max_speed_mps;
  firmware::apply_robot(d.robot, rc.controller);  // as the controller itself takes it
  rc.receiver.primary_antenna_base_m = d.robot.primary_antenna_base_m;
  rc.receiver.secondary_antenna_base_m = d.robot.secondary_antenna_base_m;
  rc.datum = d.site.datum;
}

ReplayConfig load_replay_config(const description::ConfigFiles& files,
                                const std::vector<std::string>& overrides) {
  ReplayConfig c;
  description::load_config_files(files, overrides, c, apply_description, read_replay);
  return c;
}

ReplayConfig load_replay_config(const std::string& path) {
  return load_replay_config(description::ConfigFiles{path, {}}, {});
}

}  // namespace orchard::replay
