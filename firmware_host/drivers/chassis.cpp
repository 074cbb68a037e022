#include "firmware_host/drivers/chassis.hpp"

#include <stdexcept>
#include <variant>

#include "firmware_host/drivers/agilex_protocol.hpp"

namespace orchard::firmware {

int AgilexChassis::enable_frames(can_frame* out, int max) const {
  int n = 0;
  if (n < max) out[n++] = encode_control_mode({agilex::kControlModeCan});
  if (n < max) out[n++] = encode_error_clear({0});
  return n;
}

can_frame AgilexChassis::motion_frame(double v_mps, double omega_radps) const noexcept {
  return encode_motion_command({v_mps, omega_radps, 0.0, 0.0});
}

bool AgilexChassis::apply(const can_frame& frame, int64_t now_ns,
                          ChassisFeedback& fb) const noexcept {
  const DecodeResult r = decode_feedback(frame);
  if (!r.ok()) {
    ++fb.frames_rejected;
    return false;
  }
  ++fb.frames_received;
  if (const auto* s = std::get_if<SystemState>(&*r.feedback)) {
    fb.system_time_ns = now_ns;
    fb.vehicle_state = s->vehicle_state;
    fb.control_mode = s->control_mode;
    fb.battery_v = s->battery_v;
    fb.error_bits = s->error_bits;
  } else if (const auto* m = std::get_if<MotionState>(&*r.feedback)) {
    fb.motion_time_ns = now_ns;
    fb.v_mps = m->linear_mps;
    fb.omega_radps = m->angular_radps;
  } else if (const auto* o = std::get_if<Odometry>(&*r.feedback)) {
    fb.odometry_time_ns = now_ns;
    fb.odom_left_m = o->left_m;
    fb.odom_right_m = o->right_m;
  }
  return true;
}

std::unique_ptr<ChassisProtocol> make_chassis_protocol(const std::string& name) {
  if (name == "agilex_v2") return std::make_unique<AgilexChassis>();
  throw std::invalid_argument("unknown chassis protocol '" + name + "' (known: agilex_v2)");
}

}  // namespace orchard::firmware
