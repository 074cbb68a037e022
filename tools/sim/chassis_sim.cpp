#include "tools/sim/chassis_sim.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "common/angles.hpp"
#include "firmware_host/drivers/agilex_protocol.hpp"

namespace orchard::sim {
namespace fw = orchard::firmware;

void validate(const ChassisSimConfig& c) {
  for (double hz : {c.system_state_hz, c.motion_state_hz, c.odometry_hz}) {
    if (!(hz > 0.0 && hz <= 1000.0)) {
      throw std::invalid_argument("chassis: feedback rates must be in (0, 1000] Hz");
    }
  }
  if (!(c.actuator_hz >= 0.0 && c.actuator_hz <= 1000.0)) {
    throw std::invalid_argument("chassis.actuator_hz must be in [0, 1000]");
  }
  if (!(c.command_timeout_s > 0.0)) throw std::invalid_argument("chassis.command_timeout_s must be positive");
  if (!(c.sprocket_radius_m > 0.0 && c.gear_ratio > 0.0)) {
    throw std::invalid_argument("chassis: sprocket_radius_m and gear_ratio must be positive");
  }
}

bool ChassisSim::Ticker::due(double t_s) {
  if (period_s <= 0.0 || t_s + 1e-9 < next_s) return false;
  // Keep the phase; after a long gap, restart from now rather than bursting.
  next_s = (t_s - next_s > period_s) ? t_s + period_s : next_s + period_s;
  return true;
}

ChassisSim::ChassisSim(const ChassisSimConfig& config) : config_(config) {
  validate(config_);
  system_.period_s = 1.0 / config_.system_state_hz;
  motion_.period_s = 1.0 / config_.motion_state_hz;
  odometry_.period_s = 1.0 / config_.odometry_hz;
  actuator_.period_s = config_.actuator_hz > 0.0 ? 1.0 / config_.actuator_hz : 0.0;
}

void ChassisSim::on_frame(const can_frame& frame, double t_s) {
  ++counters_.frames_rx;
  if (const auto cmd = fw::decode_motion_command(frame)) {
    if (!can_mode_ || estop_) {
      ++counters_.commands_ignored;
      return;
    }
    ++counters_.motion_commands;
    cmd_v_mps_ = cmd->linear_mps;
    cmd_omega_radps_ = cmd->angular_radps;
    last_command_s_ = t_s;
    timed_out_ = false;
  } else if (const auto mode = fw::decode_control_mode(frame)) {
    can_mode_ = mode->mode == fw::agilex::kControlModeCan;
    if (!can_mode_) cmd_v_mps_ = cmd_omega_radps_ = 0.0;
  } else if (fw::decode_error_clear(frame)) {
    error_bits_ = 0;
  } else {
    ++counters_.frames_rejected;
  }
}

void ChassisSim::set_estop(bool pressed) { estop_ = pressed; }

void ChassisSim::drive(VehiclePlant& plant, double t_s) {
  if (estop_) {
    if (!estop_braked_) plant.brake();
    estop_braked_ = true;
    plant.command(0.0, 0.0);
    return;
  }
  estop_braked_ = false;
  if (!can_mode_) {
    plant.command(0.0, 0.0);
    return;
  }
  if (t_s - last_command_s_ > config_.command_timeout_s) {
    if (!timed_out_) ++counters_.timeouts;
    timed_out_ = true;
    cmd_v_mps_ = cmd_omega_radps_ = 0.0;
  }
  plant.command(cmd_v_mps_, cmd_omega_radps_);
}

std::vector<can_frame> ChassisSim::feedback(const VehiclePlant& plant, double t_s) {
  std::vector<can_frame> out;
  const PlantState& s = plant.state();
  if (system_.due(t_s)) {
    fw::SystemState st;
    st.vehicle_state = estop_ ? 1 : 0;
    st.control_mode = can_mode_ ? fw::agilex::kControlModeCan : fw::agilex::kControlModeStandby;
    st.battery_v = config_.battery_v;
    st.error_bits = error_bits_;
    st.counter = counter_++;
    out.push_back(fw::encode_system_state(st));
  }
  if (motion_.due(t_s)) {
    fw::MotionState m;  // what the encoders see: track speeds with the nominal geometry
    m.linear_mps = plant.measured_v_mps();
    m.angular_radps = plant.measured_omega_radps();
    out.push_back(fw::encode_motion_state(m));
  }
  if (odometry_.due(t_s)) out.push_back(fw::encode_odometry({s.odom_left_m, s.odom_right_m}));
  if (actuator_.due(t_s)) {
    const double to_rpm = config_.gear_ratio * 60.0 / (2.0 * common::kPi * config_.sprocket_radius_m);
    const double tracks[2] = {s.track_left_mps, s.track_right_mps};
    const double dist[2] = {s.odom_left_m, s.odom_right_m};
    for (uint8_t i = 0; i < 2; ++i) {
      fw::ActuatorState a;
      a.index = i;
      a.speed_rpm = static_cast<int16_t>(std::lround(std::clamp(tracks[i] * to_rpm, -32768.0, 32767.0)));
      a.current_a = 1.5 + 4.0 * std::abs(tracks[i]);
      a.pulse_count = static_cast<int32_t>(std::lround(dist[i] * to_rpm / 60.0 * 1024.0));
      out.push_back(fw::encode_actuator_state(a));
    }
  }
  counters_.frames_tx += static_cast<int64_t>(out.size());
  return out;
}

}  // namespace orchard::sim
