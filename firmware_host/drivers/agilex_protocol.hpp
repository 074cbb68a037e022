#pragma once
/// AgileX V2 chassis CAN protocol (Bunker, Scout, ...): a pure codec between `struct can_frame`
/// and typed values. 500 kbit/s, 11-bit standard IDs, multi-byte fields big-endian.
///
///   0x111 motion command  int16 linear [mm/s], int16 angular [0.001 rad/s],
///                          int16 lateral [mm/s], int16 steering [0.001 rad]      (DLC 8)
///   0x421 control mode    byte0: 0x00 standby, 0x01 CAN command mode           (DLC 1)
///   0x441 error clear     byte0: 0x00 clear all, 0x01..0x08 one motor          (DLC 1)
///   0x211 system state    byte0 vehicle state (0 normal, 1 e-stop, 2 exception),
///                          byte1 control mode, bytes2-3 uint16 battery [0.1 V],
///                          bytes4-5 uint16 error bits, byte6 reserved, byte7 counter (DLC 8)
///   0x221 motion state    same layout as 0x111                                    (DLC 8)
///   0x251..0x258 actuator int16 speed [rpm], int16 current [0.1 A],
///                          int32 pulse count                                       (DLC 8)
///   0x311 odometry        int32 left [mm], int32 right [mm]                       (DLC 8)
///
/// Decoding checks the ID, rejects extended/RTR/error frames and a wrong DLC, and never throws.

#include <linux/can.h>

#include <cstdint>
#include <optional>
#include <variant>

namespace orchard::firmware {

namespace agilex {
inline constexpr canid_t kMotionCommandId = 0x111;
inline constexpr canid_t kControlModeId = 0x421;
inline constexpr canid_t kErrorClearId = 0x441;
inline constexpr canid_t kSystemStateId = 0x211;
inline constexpr canid_t kMotionStateId = 0x221;
inline constexpr canid_t kActuatorFirstId = 0x251;
inline constexpr canid_t kActuatorLastId = 0x258;
inline constexpr canid_t kOdometryId = 0x311;
inline constexpr uint8_t kControlModeStandby = 0x00;
inline constexpr uint8_t kControlModeCan = 0x01;
}  // namespace agilex

/// 0x111 (command) and 0x221 (feedback) payload, in SI units.
struct MotionCommand {
  double linear_mps = 0.0;      ///< forward speed [m/s]
  double angular_radps = 0.0;   ///< yaw rate, counter-clockwise positive [rad/s]
  double lateral_mps = 0.0;     ///< sideways speed (omni chassis only) [m/s]
  double steering_rad = 0.0;    ///< steering angle (Ackermann chassis only) [rad]
};
using MotionState = MotionCommand;

/// 0x421 payload.
struct ControlModeCommand {
  uint8_t mode = agilex::kControlModeCan;
};

/// 0x441 payload: 0 clears every error, 1..8 one motor driver.
struct ErrorClearCommand {
  uint8_t target = 0;
};

/// 0x211 payload.
struct SystemState {
  uint8_t vehicle_state = 0;  ///< 0 normal, 1 e-stop, 2 exception
  uint8_t control_mode = 0;   ///< 0 standby, 1 CAN command, 2 remote
  double battery_v = 0.0;     ///< [V]
  uint16_t error_bits = 0;
  uint8_t counter = 0;
};

/// 0x251..0x258 payload, one per actuator.
struct ActuatorState {
  uint8_t index = 0;          ///< 0..7 (ID - 0x251)
  int16_t speed_rpm = 0;      ///< [rpm]
  double current_a = 0.0;     ///< [A]
  int32_t pulse_count = 0;
};

/// 0x311 payload.
struct Odometry {
  double left_m = 0.0;   ///< [m], from int32 mm
  double right_m = 0.0;  ///< [m]
};

/// Any frame the chassis sends back.
using AgilexFeedback = std::variant<SystemState, MotionState, ActuatorState, Odometry>;

/// Why a frame was not decoded.
enum class DecodeError : uint8_t { kUnknownId, kWrongDlc, kBadFrameType };

struct DecodeResult {
  std::optional<AgilexFeedback> feedback;  ///< set on success
  DecodeError error = DecodeError::kUnknownId;
  bool ok() const { return feedback.has_value(); }
};

/// 0x111; speeds saturate at the int16 range. Non-finite inputs encode as zero.
can_frame encode_motion_command(const MotionCommand& cmd);
/// 0x221 (the chassis side: used by simulators and tests).
can_frame encode_motion_state(const MotionState& state);
can_frame encode_control_mode(const ControlModeCommand& cmd);
can_frame encode_error_clear(const ErrorClearCommand& cmd);
can_frame encode_system_state(const SystemState& state);
can_frame encode_actuator_state(const ActuatorState& state);
can_frame encode_odometry(const Odometry& odom);

/// Decodes a feedback frame (0x211, 0x221, 0x251..0x258, 0x311).
DecodeResult decode_feedback(const can_frame& frame);
/// Decodes a 0x111 command (the chassis side: simulators and tests).
std::optional<MotionCommand> decode_motion_command(const can_frame& frame);
/// Decodes a 0x421 control-mode command.
std::optional<ControlModeCommand> decode_control_mode(const can_frame& frame);
/// Decodes a 0x441 error-clear command.
std::optional<ErrorClearCommand> decode_error_clear(const can_frame& frame);

}  // namespace orchard::firmware
