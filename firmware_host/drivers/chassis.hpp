#pragma once
/// A chassis protocol behind an interface: the frames that enable command mode, the motion
/// command sent every cycle, and the feedback folded into one ChassisFeedback. AgileX V2 is the
/// implementation here; another protocol is another subclass.

#include <linux/can.h>

#include <cstdint>
#include <memory>
#include <string>

namespace orchard::firmware {

/// Everything the chassis reported, with monotonic receive times [ns] (0 = never).
struct ChassisFeedback {
  int64_t system_time_ns = 0;   ///< last system-state frame
  int64_t motion_time_ns = 0;   ///< last motion-state frame
  int64_t odometry_time_ns = 0;
  uint8_t vehicle_state = 0;    ///< 0 normal, 1 e-stop, 2 exception
  uint8_t control_mode = 0;     ///< 0 standby, 1 CAN command, 2 remote
  double battery_v = 0.0;
  uint16_t error_bits = 0;
  double v_mps = 0.0;           ///< measured forward speed
  double omega_radps = 0.0;     ///< measured yaw rate
  double odom_left_m = 0.0;
  double odom_right_m = 0.0;
  int64_t frames_received = 0;  ///< frames decoded
  int64_t frames_rejected = 0;  ///< frames with a known ID but wrong layout, or unknown IDs
  /// Latest feedback time of system or motion state [ns].
  int64_t latest_time_ns() const {
    return system_time_ns > motion_time_ns ? system_time_ns : motion_time_ns;
  }
};

class ChassisProtocol {
 public:
  virtual ~ChassisProtocol() = default;
  /// Frames to send at start (and after a reconnect) to enter command mode; at most 4.
  virtual int enable_frames(can_frame* out, int max) const = 0;
  /// The motion command for this cycle. Real-time safe.
  virtual can_frame motion_frame(double v_mps, double omega_radps) const noexcept = 0;
  /// Folds one received frame into `fb`; false when the frame was not understood.
  virtual bool apply(const can_frame& frame, int64_t now_ns, ChassisFeedback& fb) const noexcept = 0;
  virtual std::string name() const = 0;
};

/// AgileX V2 (Bunker, Scout): 0x421 CAN mode + 0x441 error clear at start, 0x111 every cycle.
class AgilexChassis final : public ChassisProtocol {
 public:
  int enable_frames(can_frame* out, int max) const override;
  can_frame motion_frame(double v_mps, double omega_radps) const noexcept override;
  bool apply(const can_frame& frame, int64_t now_ns, ChassisFeedback& fb) const noexcept override;
  std::string name() const override { return "agilex_v2"; }
};

/// "agilex_v2" -> AgilexChassis; throws std::invalid_argument for unknown names.
std::unique_ptr<ChassisProtocol> make_chassis_protocol(const std::string& name);

}  // namespace orchard::firmware
