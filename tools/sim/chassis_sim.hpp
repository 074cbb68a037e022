#pragma once
/// The AgileX V2 chassis as the controller sees it over CAN: it ignores motion commands until
/// 0x421 puts it in CAN command mode, obeys 0x111, stops by itself when commands stop coming
/// (500 ms), reports e-stop in 0x211, clears errors on 0x441, and sends 0x211 / 0x221 / 0x311
/// (and 0x251.. actuator) feedback at its own rates. Pure: frames in, frames out, time given.

#include <linux/can.h>

#include <cstdint>
#include <vector>

#include "tools/sim/vehicle_plant.hpp"

namespace orchard::sim {

struct ChassisSimConfig {
  double command_timeout_s = 0.5;    ///< stop when no 0x111 arrived for this long [s]
  double system_state_hz = 20.0;     ///< 0x211 rate [Hz]
  double motion_state_hz = 50.0;     ///< 0x221 rate [Hz]
  double odometry_hz = 50.0;         ///< 0x311 rate [Hz]
  double actuator_hz = 10.0;         ///< 0x251/0x252 (left, right drive) rate [Hz]; 0 = off
  double battery_v = 26.4;           ///< reported battery voltage [V]
  double sprocket_radius_m = 0.08;   ///< turns track speed into motor rpm (0x25x) [m]
  double gear_ratio = 30.0;          ///< motor turns per sprocket turn
};

/// Checks rates (> 0, <= 1000 Hz) and positive geometry; throws std::invalid_argument.
void validate(const ChassisSimConfig& config);

struct ChassisCounters {
  int64_t frames_rx = 0;
  int64_t motion_commands = 0;
  int64_t commands_ignored = 0;   ///< 0x111 in standby or during e-stop
  int64_t frames_rejected = 0;    ///< unknown ID or bad layout
  int64_t frames_tx = 0;
  int64_t timeouts = 0;           ///< times the command timeout stopped the vehicle
};

class ChassisSim {
 public:
  explicit ChassisSim(const ChassisSimConfig& config);

  /// Handles one frame received at simulated time t.
  void on_frame(const can_frame& frame, double t_s);
  /// Sets the e-stop button state (pressed: vehicle state 1, tracks braked, commands ignored).
  void set_estop(bool pressed);

  /// Applies the current command (or a stop) to the plant; call before each plant step.
  void drive(VehiclePlant& plant, double t_s);
  /// Feedback frames due at time t (call at least as often as the fastest rate).
  std::vector<can_frame> feedback(const VehiclePlant& plant, double t_s);

  bool can_mode() const { return can_mode_; }
  bool estop() const { return estop_; }
  const ChassisCounters& counters() const { return counters_; }

 private:
  struct Ticker {
    double period_s = 0.0;
    double next_s = 0.0;
    bool due(double t_s);
  };

  ChassisSimConfig config_;
  ChassisCounters counters_;
  bool can_mode_ = false;
  bool estop_ = false;
  bool estop_braked_ = false;
  bool timed_out_ = true;
  uint16_t error_bits_ = 0;
  uint8_t counter_ = 0;
  double last_command_s_ = -1e9;
  double cmd_v_mps_ = 0.0, cmd_omega_radps_ = 0.0;
  Ticker system_, motion_, odometry_, actuator_;
};

}  // namespace orchard::sim
