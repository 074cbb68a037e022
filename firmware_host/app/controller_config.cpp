#include "firmware_host/app/controller_config.hpp"

#include <cmath>

namespace orchard::firmware {
namespace {

using common::ConfigReader;

void read_devices(const ConfigReader& r, AppConfig& c) {
  r.read("gnss.device", c.gnss.device);
  r.read("gnss.baud", c.gnss.baud);
  r.read("gnss.reopen_interval_ms", c.gnss.reopen_interval_ms, 10, 60000);
  if (r.has("gnss.baud")) {
    try {
      baud_to_speed(c.gnss.baud);
    } catch (const std::invalid_argument& e) {
      r.fail("gnss.baud", e.what());
    }
  }
  r.read("estop.chip", c.estop.chip);
  r.read("estop.line", c.estop.line_offset, 0u, 1023u);
  r.read("estop.active_low", c.estop.active_low);
  r.read("estop.debounce_s", c.estop.debounce_s, 0.0, 1.0);
  c.loop.estop_debounce_s = c.estop.debounce_s;
}

void read_loop(const ConfigReader& r, AppConfig& c) {
  r.read("loop.rate_hz", c.loop.rate_hz, 10.0, 500.0);
  r.read("loop.rt_priority", c.loop.rt_priority, 1, 99);
  r.read("loop.cpu", c.loop.cpu, -1, 1023);
  r.read("loop.lock_memory", c.loop.lock_memory);
  r.read("loop.shutdown_timeout_s", c.loop.shutdown_timeout_s, 0.0, 10.0);
  r.read("loop.stopped_speed_mps", c.loop.stopped_speed_mps, 0.0, 1.0);
}

void read_tracking(const ConfigReader& r, AppConfig& c) {
  PurePursuitConfig& p = c.controller.pure_pursuit;
  r.read("pure_pursuit.lookahead_base_m", p.lookahead_base_m, 0.05, 20.0);
  r.read("pure_pursuit.lookahead_gain_s", p.lookahead_gain_s, 0.0, 20.0);
  r.read("pure_pursuit.lookahead_min_m", p.lookahead_min_m, 0.05, 20.0);
  r.read("pure_pursuit.lookahead_max_m", p.lookahead_max_m, 0.05, 50.0);
  if (p.lookahead_min_m > p.lookahead_max_m) {
    r.fail("pure_pursuit.lookahead_min_m", "must not exceed pure_pursuit.lookahead_max_m");
  }
  r.read("pure_pursuit.lookahead_curvature_ratio", p.lookahead_curvature_ratio, 0.0, 10.0);
  r.read("pure_pursuit.integral_gain", p.integral_gain, 0.0, 20.0);
  r.read("pure_pursuit.integral_limit_m_s", p.integral_limit_m_s, 0.0, 100.0);
  r.read("pure_pursuit.integral_band_m", p.integral_band_m, 0.0, 10.0);
  r.read("pure_pursuit.integral_on_lookahead", p.integral_on_lookahead);
  r.read("pure_pursuit.integral_reset_on_crossing", p.integral_reset_on_crossing);
  r.read("pure_pursuit.integral_leak_per_s", p.integral_leak_per_s, 0.0, 100.0);
  r.read("pure_pursuit.projection_back_m", p.projection_back_m, 0.0, 100.0);
  r.read("pure_pursuit.projection_ahead_m", p.projection_ahead_m, 0.1, 100.0);
  SpeedControlConfig& s = c.controller.speed;  // the limits come from robot.yaml
  r.read("speed.stop_decel_mps2", s.stop_decel_mps2, 0.01, 20.0);
  r.read("speed.lateral_accel_max_mps2", s.lateral_accel_max_mps2, 0.01, 20.0);
  r.read("speed.curvature_preview_m", s.curvature_preview_m, 0.0, 50.0);
  r.read("speed.heading_slowdown_rad", s.heading_slowdown_rad, 0.01, 3.2);
  r.read("speed.min_speed_mps", s.min_speed_mps, 0.0, 5.0);
  r.read("speed.end_decel_mps2", s.end_decel_mps2, 0.01, 20.0);
  r.read("goal_tolerance_m", c.controller.goal_tolerance_m, 0.0, 10.0);
  r.read("pose_prediction_max_s", c.controller.pose_prediction_max_s, 0.0, 1.0);
}

void read_safety(const ConfigReader& r, AppConfig& c) {
  SafetyConfig& s = c.controller.safety;
  r.read("safety.gnss_timeout_s", s.gnss_timeout_s, 0.01, 10.0);
  r.read("safety.heading_timeout_s", s.heading_timeout_s, 0.01, 10.0);
  r.read("safety.min_fix_quality", s.min_fix_quality, 1, 5);
  r.read("safety.allow_rtk_float", s.allow_rtk_float);
  r.read("safety.max_lateral_error_m", s.max_lateral_error_m, 0.01, 100.0);
  r.read("safety.chassis_timeout_s", s.chassis_timeout_s, 0.01, 10.0);
  r.read("safety.max_can_write_failures", s.max_can_write_failures, 1, 1000);
  int max_samples = static_cast<int>(c.path_limits.max_samples);
  r.read("path_limits.max_samples", max_samples, 2, 10'000'000);
  c.path_limits.max_samples = static_cast<std::size_t>(max_samples);
  r.read("path_limits.max_step_m", c.path_limits.max_step_m, 0.001, 100.0);
  r.read("path_limits.max_speed_mps", c.path_limits.max_speed_mps, 0.0, 20.0);
  r.read("path_delivery.resend_after_s", c.path_resend_after_s, 0.01, 10.0);
  r.read("path_delivery.stall_timeout_s", c.path_stall_timeout_s, 0.1, 600.0);
  r.read("safety.commander_timeout_s", c.commander_timeout_s, 0.0, 60.0);
}

void read_law_and_estimator(const ConfigReader& r, AppConfig& c) {
  std::string law = to_string(c.controller.law);
  r.read("control_law", law);
  const auto parsed = tracking_law_from_string(law);
  if (!parsed) r.fail("control_law", "expected lqr or pure_pursuit, got '" + law + "'");
  c.controller.law = *parsed;
  LateralLqrConfig& q = c.controller.lqr;
  r.read("lqr.actuator_lag_s", q.actuator_lag_s, 0.0, 2.0);
  r.read("lqr.actuator_delay_s", q.actuator_delay_s, 0.0, 2.0);
  r.read("lqr.weight_integral", q.weight_integral, 0.0, 1e9);
  r.read("lqr.weight_lateral", q.weight_lateral, 1e-6, 1e9);
  r.read("lqr.weight_heading", q.weight_heading, 0.0, 1e9);
  r.read("lqr.weight_omega", q.weight_omega, 1e-6, 1e9);
  r.read("lqr.schedule_min_speed_mps", q.schedule_min_speed_mps, 0.01, 5.0);
  r.read("lqr.schedule_max_speed_mps", q.schedule_max_speed_mps, 0.02, 10.0);
  r.read("lqr.curvature_preview_s", q.curvature_preview_s, 0.0, 2.0);
  r.read("lqr.integral_limit_m_s", q.integral_limit_m_s, 0.0, 100.0);
  r.read("lqr.integral_band_m", q.integral_band_m, 0.0, 10.0);
  r.read("lqr.max_correction_radps", q.max_correction_radps, 0.01, 10.0);
  r.read("lqr.projection_back_m", q.projection_back_m, 0.0, 100.0);
  r.read("lqr.projection_ahead_m", q.projection_ahead_m, 0.1, 100.0);
  if (q.schedule_min_speed_mps >= q.schedule_max_speed_mps) {
    r.fail("lqr.schedule_min_speed_mps", "must be below lqr.schedule_max_speed_mps");
  }
  StateEstimatorConfig& e = c.controller.estimator;
  r.read("estimator.enabled", c.controller.estimator_enabled);
  r.read("estimator.yaw_noise_rad2pm", e.yaw_noise_rad2pm, 0.0, 1.0);
  r.read("estimator.lateral_noise_m2pm", e.lateral_noise_m2pm, 0.0, 1.0);
  r.read("estimator.longitudinal_noise_m2pm", e.longitudinal_noise_m2pm, 0.0, 1.0);
  r.read("estimator.yaw_noise_still_rad2ps", e.yaw_noise_still_rad2ps, 0.0, 1.0);
  r.read("estimator.slip_noise_per_s", e.slip_noise_per_s, 0.0, 1.0);
  r.read("estimator.command_noise_m2ps", e.command_noise_m2ps, 0.0, 10.0);
  r.read("estimator.command_yaw_noise_rad2ps", e.command_yaw_noise_rad2ps, 0.0, 10.0);
  r.read("estimator.odometry_timeout_s", e.odometry_timeout_s, 0.001, 10.0);
  r.read("estimator.rtk_correlated_fraction", e.rtk_correlated_fraction, 0.0, 0.999);
  r.read("estimator.rtk_correlation_s", e.rtk_correlation_s, 0.01, 1000.0);
  r.read("estimator.rtk_sigma_fixed_m", e.rtk_sigma_fixed_m, 1e-4, 100.0);
  r.read("estimator.rtk_sigma_float_m", e.rtk_sigma_float_m, 1e-4, 100.0);
  r.read("estimator.rtk_sigma_other_m", e.rtk_sigma_other_m, 1e-4, 1000.0);
  r.read("estimator.rtk_sigma_min_m", e.rtk_sigma_min_m, 1e-5, 10.0);
  double heading_sigma_deg = e.heading_sigma_rad * 180.0 / M_PI;
  r.read("estimator.heading_sigma_deg", heading_sigma_deg, 0.001, 90.0);
  e.heading_sigma_rad = heading_sigma_deg * M_PI / 180.0;
  r.read("estimator.position_gate", e.position_gate, 0.0, 1e6);
  r.read("estimator.heading_gate", e.heading_gate, 0.0, 1e6);
  r.read("estimator.gnss_min_latency_s", e.gnss_min_latency_s, 0.0, 1.0);
  r.read("estimator.speed_ratio_initial_sigma", e.speed_ratio_initial_sigma, 0.0, 1.0);
  r.read("estimator.icr_expansion_prior", e.icr_expansion_prior, 0.5, 5.0);
  r.read("estimator.icr_expansion_initial_sigma", e.icr_expansion_initial_sigma, 0.0, 5.0);
  r.read("estimator.icr_growth_initial_sigma_s", e.icr_growth_initial_sigma_s, 0.0, 5.0);
  r.read("estimator.sideslip_initial_sigma_s", e.sideslip_initial_sigma_s, 0.0, 1.0);
  SafetyConfig& s = c.controller.safety;
  r.read("safety.max_position_sigma_m", s.max_position_sigma_m, 0.001, 100.0);
  r.read("safety.max_position_sigma_float_m", s.max_position_sigma_float_m, 0.001, 100.0);
  r.read("safety.max_heading_sigma_rad", s.max_heading_sigma_rad, 0.0001, 3.2);
  r.read("safety.estimator_gnss_timeout_s", s.estimator_gnss_timeout_s, 0.01, 10.0);
  r.read("safety.estimator_heading_timeout_s", s.estimator_heading_timeout_s, 0.01, 10.0);
}

}  // namespace

void read_config(const ConfigReader& r, AppConfig& c) {
  read_devices(r, c);
  read_loop(r, c);
  read_tracking(r, c);
  read_safety(r, c);
  read_law_and_estimator(r, c);
  r.read("lcm.url", c.lcm_url);
  r.read("lcm.status_rate_hz", c.status_rate_hz, 2.0, 100.0);
  r.read("security.key_file", c.key_file);
  r.read("security.window_s", c.signature_window_s, 0.01, 60.0);
  r.read("log_level", c.log_level);
}

void apply_robot(const description::RobotDescription& robot, ControllerConfig& controller) {
  AntennaConfig& a = controller.antenna;
  a.primary_x_m = robot.primary_antenna_base_m.x();
  a.primary_y_m = robot.primary_antenna_base_m.y();
  a.heading_offset_rad = robot.heading_offset_rad();
  SpeedControlConfig& s = controller.speed;
  s.max_speed_mps = robot.max_speed_mps;
  s.max_omega_radps = robot.max_yaw_rate_radps;
  s.accel_mps2 = robot.accel_mps2;
  s.decel_mps2 = robot.decel_mps2;
}

void apply_description(const description::Description& d, AppConfig& c) {
  c.can_endpoint = d.robot.can_endpoint;
  c.chassis_protocol = d.robot.chassis_protocol;
  apply_robot(d.robot, c.controller);
  c.datum = d.site.datum;
  c.geoid_separation_m = d.site.geoid_separation_m;
}

AppConfig load_controller_config(const description::ConfigFiles& files,
                                 const std::vector<std::string>& overrides) {
  AppConfig cfg;
  description::load_config_files(files, overrides, cfg, apply_description,
                                 [](const ConfigReader& r, AppConfig& c) { read_config(r, c); });
  return cfg;
}

}  // namespace orchard::firmware
