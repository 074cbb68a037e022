#include "tools/sim/closed_loop.hpp"

#include <cmath>

#include "firmware_host/drivers/chassis.hpp"
#include "firmware_host/drivers/gnss_fix.hpp"
#include "firmware_host/drivers/nmea_parser.hpp"
#include "firmware_host/rt/sensor_inputs.hpp"
#include "tools/sim/sim_world.hpp"

namespace orchard::sim {
namespace {

using firmware::ControllerState;

bool latched(ControllerState s) {
  return s == ControllerState::kEstop || s == ControllerState::kFault;
}

// The controller's inputs from what its drivers have accumulated.
firmware::ControllerInputs inputs_from(const firmware::GnssFix& fix, const firmware::ChassisFeedback& fb,
                                       int64_t now_ns, double dt_s) {
  firmware::ControllerInputs in;
  in.now_ns = now_ns;
  in.dt_s = dt_s;
  firmware::set_gnss_inputs(fix, in);
  firmware::set_chassis_inputs(fb, in);
  return in;
}

}  // namespace

firmware::AntennaConfig antenna_for(const RtkReceiverConfig& rtk) {
  firmware::AntennaConfig a;
  a.primary_x_m = rtk.primary_antenna_base_m.x();
  a.primary_y_m = rtk.primary_antenna_base_m.y();
  const Eigen::Vector3d b = rtk.secondary_antenna_base_m - rtk.primary_antenna_base_m;
  a.heading_offset_rad = std::atan2(b.y(), b.x());
  return a;
}

ClosedLoopResult run_closed_loop(const ClosedLoopConfig& cfg, const common::Path& path) {
  SimConfig sim = cfg.sim;
  if (sim.utc_start_us == 0) sim.utc_start_us = 1'765'540'800'000'000;  // fixed: repeatable
  SimWorld world(sim);
  firmware::ControllerConfig controller_config = cfg.controller;
  controller_config.lqr.period_s = 1.0 / cfg.control_rate_hz;  // the LQR is designed per rate
  firmware::Controller controller(controller_config);
  firmware::AgilexChassis protocol;
  firmware::NmeaStreamParser parser;
  firmware::GnssFixBuilder fix_builder(sim.datum);
  firmware::ChassisFeedback feedback;
  const firmware::PathView view{&path, 1, !common::validate_path(path).has_value()};

  ClosedLoopResult r;
  const double dt = sim.physics_step_s, control_period = 1.0 / cfg.control_rate_hz;
  double next_control = 0.0, next_truth = 0.0, next_estimate = 0.0, done_since = -1.0;
  bool started = false, enabled = false;
  ControllerState last_state = controller.state();
  while (world.t_s() < cfg.timeout_s) {
    const StepOutput out = world.step(dt);
    const double t = world.t_s();
    const auto now_ns = static_cast<int64_t>(std::llround(t * 1e9));
    parser.feed(out.serial_bytes, [&](const firmware::NmeaSentence& s) { fix_builder.apply(s, now_ns); });
    for (const can_frame& f : out.can_frames) protocol.apply(f, now_ns, feedback);
    if (t >= next_truth - 1e-9) {
      next_truth += 1.0 / cfg.truth_rate_hz;
      const PlantState& s = world.truth();
      r.truth.push_back({t, s.pose.x_m, s.pose.y_m, s.pose.yaw_rad, s.v_mps});
    }
    if (t + 1e-9 < next_control) continue;
    next_control += control_period;
    if (!enabled) {  // what the app does at start: command mode, clear errors
      can_frame frames[4];
      const int n = protocol.enable_frames(frames, 4);
      for (int i = 0; i < n; ++i) world.receive(frames[i]);
      enabled = true;
    }
    firmware::ControllerInputs in = inputs_from(fix_builder.fix(), feedback, now_ns, control_period);
    in.path = view;
    if (!started && t >= cfg.start_after_s) {
      in.request = firmware::Request::kStart;
      started = true;
    }
    const firmware::ControllerOutput o = controller.step(in);
    ++r.control_cycles;
    if (cfg.estimate_rate_hz > 0.0 && t >= next_estimate - 1e-9) {
      next_estimate += 1.0 / cfg.estimate_rate_hz;
      const PlantState& s = world.truth();
      r.estimates.push_back({t, s.pose, s.v_mps, s.omega_radps, o.estimate, o.state, o.fault});
    }
    r.max_abs_omega_cmd_radps = std::max(r.max_abs_omega_cmd_radps, std::abs(o.omega_radps));
    world.receive(protocol.motion_frame(o.v_mps, o.omega_radps));
    if (o.state != last_state) {
      r.states.push_back({t, o.state, o.fault});
      last_state = o.state;
      if (o.state == ControllerState::kFinished && r.finish_t_s < 0.0) r.finish_t_s = t;
    }
    const bool done = o.state == ControllerState::kFinished ||
                      (latched(o.state) && std::abs(world.truth().v_mps) < 0.01);
    if (done && done_since < 0.0) done_since = t;
    if (!done) done_since = -1.0;
    if (done_since >= 0.0 && t - done_since >= cfg.settle_after_finish_s) break;
  }
  r.final_state = controller.state();
  r.estimator = controller.estimator().counters();
  r.end_t_s = world.t_s();
  r.timed_out = world.t_s() >= cfg.timeout_s;
  r.nmea_bad = parser.counters().total_bad();
  return r;
}

}  // namespace orchard::sim
