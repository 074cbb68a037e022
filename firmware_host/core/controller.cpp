#include "firmware_host/core/controller.hpp"

#include <algorithm>
#include <cmath>

#include "common/enum_names.hpp"

namespace orchard::firmware {

const char* to_string(ControllerState state) {
  switch (state) {
    case ControllerState::kIdle: return "idle";
    case ControllerState::kFollowing: return "following";
    case ControllerState::kPaused: return "paused";
    case ControllerState::kFinished: return "finished";
    case ControllerState::kEstop: return "estop";
    case ControllerState::kFault: return "fault";
    case ControllerState::kStopping: return "stopping";
  }
  return "unknown";
}

const char* to_string(TrackingLaw law) {
  switch (law) {
    case TrackingLaw::kPurePursuit: return "pure_pursuit";
    case TrackingLaw::kLateralLqr: return "lqr";
  }
  return "unknown";
}

std::optional<TrackingLaw> tracking_law_from_string(const std::string& name) {
  return common::value_named(name, {TrackingLaw::kPurePursuit, TrackingLaw::kLateralLqr});
}

ControllerConfig paper_controller_config(ControllerConfig base) {
  base.law = TrackingLaw::kPurePursuit;
  base.estimator_enabled = false;
  return base;
}

common::Se2 Controller::predict(const common::Se2& T, const ControllerInputs& in) const {
  const double age_s = std::clamp(static_cast<double>(in.now_ns - in.gnss_position_time_ns) * 1e-9,
                                  0.0, config_.pose_prediction_max_s);
  if (age_s <= 0.0 || in.chassis_time_ns == 0) return T;
  // Constant (v, omega) over the age: the exact arc, midpoint heading is close enough here.
  const double dyaw = in.chassis_omega_radps * age_s;
  const double yaw_mid = T.yaw_rad + 0.5 * dyaw;
  const double d = in.chassis_v_mps * age_s;
  return {T.x_m + d * std::cos(yaw_mid), T.y_m + d * std::sin(yaw_mid),
          common::wrap_angle(T.yaw_rad + dyaw)};
}

Controller::Controller(const ControllerConfig& config)
    : config_(config),
      pursuit_(config.pure_pursuit),
      lqr_(config.lqr),
      estimator_(config.estimator, config.antenna),
      speed_(config.speed) {}

void Controller::update_estimator(const ControllerInputs& in) {
  if (!config_.estimator_enabled) return;
  const int64_t odom_ns = in.chassis_motion_time_ns != 0 ? in.chassis_motion_time_ns
                                                          : in.chassis_time_ns;
  const bool odom_fresh = odom_ns != 0 && static_cast<double>(in.now_ns - odom_ns) * 1e-9 <=
                                              config_.estimator.odometry_timeout_s;
  // The chassis' odometry when fresh, else the last command (what the tracks were told).
  const MotionInput u = odom_fresh ? MotionInput{in.chassis_v_mps, in.chassis_omega_radps, true}
                                   : MotionInput{v_prev_mps_, omega_prev_radps_, false};
  estimator_.predict(in.now_ns, u);
  if (in.gnss_position_time_ns != 0 && in.gnss_position_time_ns != last_position_time_ns_) {
    last_position_time_ns_ = in.gnss_position_time_ns;
    PositionMeasurement m;
    m.receive_time_ns = in.gnss_position_time_ns;
    m.epoch_utime_us = in.gnss_epoch_utime_us;
    m.east_m = in.antenna_east_m;
    m.north_m = in.antenna_north_m;
    m.quality = in.gnss_quality;
    m.gst_valid = in.gnss_gst_valid;
    m.std_east_m = in.gnss_std_east_m;
    m.std_north_m = in.gnss_std_north_m;
    estimator_.update_position(m);
  }
  if (in.gnss_heading_time_ns != 0 && in.gnss_heading_time_ns != last_heading_time_ns_) {
    last_heading_time_ns_ = in.gnss_heading_time_ns;
    estimator_.update_heading({in.gnss_heading_time_ns, in.gnss_epoch_utime_us, in.heading_true_deg});
  }
}

void Controller::enter_fault(FaultReason reason) {
  state_ = ControllerState::kFault;
  fault_ = reason;
}

void Controller::handle_request(const ControllerInputs& in, bool estop, FaultReason loc,
                                FaultReason chassis) {
  switch (in.request) {
    case Request::kNone: return;
    case Request::kStart: {
      if (state_ == ControllerState::kEstop || state_ == ControllerState::kFault) return;
      const PathView& p = in.path;
      const bool id_ok = in.request_path_id == 0 || in.request_path_id == p.path_id;
      if (p.path == nullptr || !p.valid || !id_ok) return enter_fault(FaultReason::kInvalidPath);
      if (loc != FaultReason::kNone) return enter_fault(loc);
      if (chassis != FaultReason::kNone) return enter_fault(chassis);
      path_id_ = p.path_id;
      pursuit_.reset();
      lqr_.reset();
      state_ = ControllerState::kFollowing;
      return;
    }
    case Request::kPause:
      if (state_ == ControllerState::kFollowing) state_ = ControllerState::kPaused;
      return;
    case Request::kResume:
      if (state_ == ControllerState::kPaused) state_ = ControllerState::kFollowing;
      return;
    case Request::kStop:
      if (state_ == ControllerState::kFollowing || state_ == ControllerState::kPaused) {
        state_ = ControllerState::kStopping;
      } else if (state_ == ControllerState::kFinished) {
        state_ = ControllerState::kIdle;
      }
      return;
    case Request::kResetEstop:
      if (state_ == ControllerState::kEstop && !estop) state_ = ControllerState::kIdle;
      return;
    case Request::kResetFault:
      if (state_ == ControllerState::kFault) {
        state_ = ControllerState::kIdle;
        fault_ = FaultReason::kNone;
      }
      return;
  }
}

ControllerOutput Controller::step(const ControllerInputs& in) {
  update_estimator(in);
  const StateEstimate estimate =
      config_.estimator_enabled ? estimator_.estimate() : StateEstimate{};
  const SafetyInputs si{in.now_ns, in.gnss_position_time_ns, in.gnss_heading_time_ns,
                        in.gnss_quality, in.chassis_time_ns, in.chassis_vehicle_state,
                        in.can_write_failures, config_.estimator_enabled, estimate.valid,
                        estimate.position_sigma_m, estimate.heading_sigma_rad};
  // The chassis' own e-stop (vehicle state 1) counts as pressed while its report is fresh.
  const bool chassis_fresh =
      in.chassis_time_ns != 0 &&
      static_cast<double>(in.now_ns - in.chassis_time_ns) * 1e-9 <= config_.safety.chassis_timeout_s;
  const bool estop = in.estop_line || (chassis_fresh && in.chassis_vehicle_state == 1);
  const FaultReason loc = check_localisation(si, config_.safety);
  const bool moving_state = state_ == ControllerState::kFollowing ||
                            state_ == ControllerState::kPaused ||
                            state_ == ControllerState::kStopping;
  const FaultReason chassis = check_chassis(si, config_.safety, moving_state);

  if (estop) {
    state_ = ControllerState::kEstop;  // latched; overrides everything, even FAULT
  } else {
    if (in.clock_stalled) enter_fault(FaultReason::kClockStalled);
    handle_request(in, estop, check_localisation(si, config_.safety, true),
                   check_chassis(si, config_.safety, true));
    if (state_ == ControllerState::kFollowing && loc != FaultReason::kNone) enter_fault(loc);
    if (state_ != ControllerState::kFault && state_ != ControllerState::kEstop &&
        chassis != FaultReason::kNone) {
      enter_fault(chassis);
    }
    const bool active = state_ == ControllerState::kFollowing || state_ == ControllerState::kPaused;
    if (active && (!in.path.valid || in.path.path_id != path_id_)) {
      // Replaced under us: an invalid path is a fault; a valid new one stops us to IDLE until a
      // START names it.
      if (!in.path.valid) {
        enter_fault(FaultReason::kInvalidPath);
      } else {
        state_ = ControllerState::kStopping;
      }
    }
  }

  ControllerOutput out;
  out.path_id = path_id_;
  out.estimate = estimate;
  if (estimate.valid) {
    out.pose_valid = true;
    out.T_map_base = estimate.T_map_base;
  } else if (!config_.estimator_enabled &&
             (loc == FaultReason::kNone || loc == FaultReason::kFixQuality)) {
    out.pose_valid = in.gnss_position_time_ns != 0 && in.gnss_heading_time_ns != 0;
    out.T_map_base = base_pose_from_antenna(in.antenna_east_m, in.antenna_north_m,
                                            in.heading_true_deg, config_.antenna);
    out.T_map_base = predict(out.T_map_base, in);
  }
  if (state_ == ControllerState::kFollowing) {
    follow(in, out);
  } else if (state_ == ControllerState::kEstop) {
    v_prev_mps_ = omega_prev_radps_ = 0.0;  // the chassis cuts power; command zero at once
  } else {
    controlled_stop(in, out);
  }
  out.state = state_;
  out.fault = fault_;
  return out;
}

void Controller::follow(const ControllerInputs& in, ControllerOutput& out) {
  const common::Path& path = *in.path.path;
  const double omega_now =
      out.estimate.valid ? out.estimate.omega_radps : in.chassis_omega_radps;
  PurePursuitResult pp =
      config_.law == TrackingLaw::kLateralLqr
          ? lqr_.step(path, out.T_map_base, v_prev_mps_, omega_now, in.dt_s)
          : pursuit_.step(path, out.T_map_base, v_prev_mps_, in.dt_s);
  out.tracking_valid = true;
  out.heading_error_rad = pp.projection.heading_error_rad(out.T_map_base.yaw_rad);
  out.segment_kind = pp.projection.kind;
  if (std::abs(pp.projection.lateral_error_m) > config_.safety.max_lateral_error_m) {
    out.tracking = pp;
    enter_fault(FaultReason::kLateralError);
    controlled_stop(in, out);
    return;
  }
  const double target = speed_.target(path, pp.projection.s_m, pp.curvature_radpm,
                                       out.heading_error_rad, pp.remaining_m);
  const SpeedCommand cmd =
      speed_.command(target, pp.curvature_radpm, pp.omega_correction_radps, v_prev_mps_, in.dt_s);
  out.tracking = pp;
  out.speed_target_mps = target;
  if (pp.remaining_m <= config_.goal_tolerance_m && cmd.v_mps < 0.05) {
    state_ = ControllerState::kFinished;
    v_prev_mps_ = omega_prev_radps_ = 0.0;
    return;
  }
  out.v_mps = v_prev_mps_ = cmd.v_mps;
  out.omega_radps = omega_prev_radps_ = cmd.omega_radps;
  out.enabled = true;
}

void Controller::controlled_stop(const ControllerInputs& in, ControllerOutput& out) {
  const SpeedCommand cmd = speed_.stop_step(v_prev_mps_, omega_prev_radps_, in.dt_s);
  out.v_mps = v_prev_mps_ = cmd.v_mps;
  out.omega_radps = omega_prev_radps_ = cmd.omega_radps;
  out.enabled = false;
  if (state_ == ControllerState::kStopping && cmd.v_mps == 0.0) state_ = ControllerState::kIdle;
}

}  // namespace orchard::firmware
