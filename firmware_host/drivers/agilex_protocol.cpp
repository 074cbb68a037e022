#include "firmware_host/drivers/agilex_protocol.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace orchard::firmware {
namespace {

can_frame make_frame(canid_t id, uint8_t dlc) {
  can_frame f{};
  f.can_id = id;
  f.can_dlc = dlc;
  return f;
}

int16_t saturate_i16(double value) {
  if (!std::isfinite(value)) return 0;
  const double r = std::round(value);
  return static_cast<int16_t>(std::clamp(r, -32768.0, 32767.0));
}

int32_t saturate_i32(double value) {
  if (!std::isfinite(value)) return 0;
  const double r = std::round(value);
  return static_cast<int32_t>(std::clamp(r, -2147483648.0, 2147483647.0));
}

void put_u16(uint8_t* p, uint16_t v) {
  p[0] = static_cast<uint8_t>(v >> 8);
  p[1] = static_cast<uint8_t>(v & 0xFF);
}
void put_i16(uint8_t* p, int16_t v) { put_u16(p, static_cast<uint16_t>(v)); }
void put_i32(uint8_t* p, int32_t v) {
  const auto u = static_cast<uint32_t>(v);
  p[0] = static_cast<uint8_t>(u >> 24);
  p[1] = static_cast<uint8_t>((u >> 16) & 0xFF);
  p[2] = static_cast<uint8_t>((u >> 8) & 0xFF);
  p[3] = static_cast<uint8_t>(u & 0xFF);
}
uint16_t get_u16(const uint8_t* p) { return static_cast<uint16_t>((p[0] << 8) | p[1]); }
int16_t get_i16(const uint8_t* p) { return static_cast<int16_t>(get_u16(p)); }
int32_t get_i32(const uint8_t* p) {
  const uint32_t u = (static_cast<uint32_t>(p[0]) << 24) | (static_cast<uint32_t>(p[1]) << 16) |
                     (static_cast<uint32_t>(p[2]) << 8) | static_cast<uint32_t>(p[3]);
  return static_cast<int32_t>(u);
}

can_frame encode_motion(canid_t id, const MotionCommand& m) {
  can_frame f = make_frame(id, 8);
  put_i16(&f.data[0], saturate_i16(m.linear_mps * 1000.0));
  put_i16(&f.data[2], saturate_i16(m.angular_radps * 1000.0));
  put_i16(&f.data[4], saturate_i16(m.lateral_mps * 1000.0));
  put_i16(&f.data[6], saturate_i16(m.steering_rad * 1000.0));
  return f;
}

MotionCommand decode_motion(const can_frame& f) {
  MotionCommand m;
  m.linear_mps = get_i16(&f.data[0]) * 1e-3;
  m.angular_radps = get_i16(&f.data[2]) * 1e-3;
  m.lateral_mps = get_i16(&f.data[4]) * 1e-3;
  m.steering_rad = get_i16(&f.data[6]) * 1e-3;
  return m;
}

/// Standard data frame with the given ID (no EFF/RTR/ERR flag).
bool is_plain(const can_frame& f) {
  return (f.can_id & (CAN_EFF_FLAG | CAN_RTR_FLAG | CAN_ERR_FLAG)) == 0;
}
bool is_frame(const can_frame& f, canid_t id, uint8_t dlc) {
  return is_plain(f) && (f.can_id & CAN_SFF_MASK) == id && f.can_dlc == dlc;
}

}  // namespace

can_frame encode_motion_command(const MotionCommand& cmd) {
  return encode_motion(agilex::kMotionCommandId, cmd);
}
can_frame encode_motion_state(const MotionState& state) {
  return encode_motion(agilex::kMotionStateId, state);
}

can_frame encode_control_mode(const ControlModeCommand& cmd) {
  can_frame f = make_frame(agilex::kControlModeId, 1);
  f.data[0] = cmd.mode;
  return f;
}

can_frame encode_error_clear(const ErrorClearCommand& cmd) {
  can_frame f = make_frame(agilex::kErrorClearId, 1);
  f.data[0] = cmd.target;
  return f;
}

can_frame encode_system_state(const SystemState& s) {
  can_frame f = make_frame(agilex::kSystemStateId, 8);
  f.data[0] = s.vehicle_state;
  f.data[1] = s.control_mode;
  const double decivolts = std::clamp(std::isfinite(s.battery_v) ? s.battery_v * 10.0 : 0.0,
                                      0.0, 65535.0);
  put_u16(&f.data[2], static_cast<uint16_t>(std::lround(decivolts)));
  put_u16(&f.data[4], s.error_bits);
  f.data[6] = 0;
  f.data[7] = s.counter;
  return f;
}

can_frame encode_actuator_state(const ActuatorState& a) {
  can_frame f = make_frame(agilex::kActuatorFirstId + std::min<uint8_t>(a.index, 7), 8);
  put_i16(&f.data[0], a.speed_rpm);
  put_i16(&f.data[2], saturate_i16(a.current_a * 10.0));
  put_i32(&f.data[4], a.pulse_count);
  return f;
}

can_frame encode_odometry(const Odometry& o) {
  can_frame f = make_frame(agilex::kOdometryId, 8);
  put_i32(&f.data[0], saturate_i32(o.left_m * 1000.0));
  put_i32(&f.data[4], saturate_i32(o.right_m * 1000.0));
  return f;
}

DecodeResult decode_feedback(const can_frame& f) {
  DecodeResult r;
  if (!is_plain(f)) {
    r.error = DecodeError::kBadFrameType;
    return r;
  }
  const canid_t id = f.can_id & CAN_SFF_MASK;
  const bool known = id == agilex::kSystemStateId || id == agilex::kMotionStateId ||
                     id == agilex::kOdometryId ||
                     (id >= agilex::kActuatorFirstId && id <= agilex::kActuatorLastId);
  if (!known) {
    r.error = DecodeError::kUnknownId;
    return r;
  }
  if (f.can_dlc != 8) {
    r.error = DecodeError::kWrongDlc;
    return r;
  }
  if (id == agilex::kSystemStateId) {
    SystemState s;
    s.vehicle_state = f.data[0];
    s.control_mode = f.data[1];
    s.battery_v = get_u16(&f.data[2]) * 0.1;
    s.error_bits = get_u16(&f.data[4]);
    s.counter = f.data[7];
    r.feedback = s;
  } else if (id == agilex::kMotionStateId) {
    r.feedback = decode_motion(f);
  } else if (id == agilex::kOdometryId) {
    r.feedback = Odometry{get_i32(&f.data[0]) * 1e-3, get_i32(&f.data[4]) * 1e-3};
  } else {
    ActuatorState a;
    a.index = static_cast<uint8_t>(id - agilex::kActuatorFirstId);
    a.speed_rpm = get_i16(&f.data[0]);
    a.current_a = get_i16(&f.data[2]) * 0.1;
    a.pulse_count = get_i32(&f.data[4]);
    r.feedback = a;
  }
  return r;
}

std::optional<MotionCommand> decode_motion_command(const can_frame& f) {
  if (!is_frame(f, agilex::kMotionCommandId, 8)) return std::nullopt;
  return decode_motion(f);
}

std::optional<ControlModeCommand> decode_control_mode(const can_frame& f) {
  if (!is_frame(f, agilex::kControlModeId, 1)) return std::nullopt;
  return ControlModeCommand{f.data[0]};
}

std::optional<ErrorClearCommand> decode_error_clear(const can_frame& f) {
  if (!is_frame(f, agilex::kErrorClearId, 1)) return std::nullopt;
  return ErrorClearCommand{f.data[0]};
}

}  // namespace orchard::firmware
