#pragma once
/// The tracking controller: state machine, safety and pure pursuit with speed control, one
/// step per control cycle. Pure (no I/O, no allocation in step()).
///
/// States: IDLE, FOLLOWING, PAUSED, FINISHED, ESTOP (latched until the line is released and a
/// reset requested), FAULT (latched with a reason until reset), STOPPING (a controlled stop
/// after CMD_STOP, then IDLE).

#include <cstdint>
#include <optional>
#include <string>

#include "common/path.hpp"
#include "common/se2.hpp"
#include "firmware_host/core/antenna.hpp"
#include "firmware_host/core/lateral_lqr.hpp"
#include "firmware_host/core/pure_pursuit.hpp"
#include "firmware_host/core/safety.hpp"
#include "firmware_host/core/speed_control.hpp"
#include "firmware_host/core/state_estimator.hpp"

namespace orchard::firmware {

/// Values equal controller_status_t STATE_*.
enum class ControllerState : int8_t {
  kIdle = 0, kFollowing = 1, kPaused = 2, kFinished = 3, kEstop = 4, kFault = 5, kStopping = 6
};
const char* to_string(ControllerState state);

/// Values equal control_request_t CMD_* (0 = no request this cycle).
enum class Request : int8_t {
  kNone = 0, kStart = 1, kPause = 2, kResume = 3, kStop = 4, kResetEstop = 5, kResetFault = 6
};

/// The tracking law.
enum class TrackingLaw : int8_t {
  kPurePursuit = 0,  ///< the paper: Ld = Ld0 + Kv |v|, integral Ki (pure_pursuit section)
  kLateralLqr = 1,   ///< LQR on the path error, curvature feed-forward, speed-scheduled gains
};
const char* to_string(TrackingLaw law);
/// "pure_pursuit" | "lqr"; std::nullopt otherwise.
std::optional<TrackingLaw> tracking_law_from_string(const std::string& name);

struct ControllerConfig {
  PurePursuitConfig pure_pursuit;
  SpeedControlConfig speed;
  SafetyConfig safety;
  AntennaConfig antenna;
  double goal_tolerance_m = 0.15;  ///< FINISHED when this close to the end (and stopped) [m]
  /// Dead-reckon the GNSS pose forward by its age with the chassis' measured (v, omega), up to
  /// this long (0 disables) [s]: compensates the receiver's epoch spacing and latency.
  double pose_prediction_max_s = 0.15;
  TrackingLaw law = TrackingLaw::kLateralLqr;
  LateralLqrConfig lqr;
  /// Run the loop on the state estimator's pose (false: the raw fix dead-reckoned by its age,
  /// the paper's set-up) [-].
  bool estimator_enabled = true;
  StateEstimatorConfig estimator;
};

/// The paper's controller: pure pursuit on the raw RTK fix, no estimator (kept reproducible).
ControllerConfig paper_controller_config(ControllerConfig base = {});

/// The path the loop currently holds (a snapshot owned by the caller).
struct PathView {
  const common::Path* path = nullptr;  ///< nullptr: no path received
  int64_t path_id = 0;
  bool valid = false;                  ///< passed validate_path
};

struct ControllerInputs {
  int64_t now_ns = 0;
  double dt_s = 0.02;
  // GNSS (primary antenna, map frame)
  int64_t gnss_position_time_ns = 0;
  int64_t gnss_heading_time_ns = 0;
  int gnss_quality = 0;
  double antenna_east_m = 0.0;
  double antenna_north_m = 0.0;
  double heading_true_deg = 0.0;
  // chassis
  int64_t chassis_time_ns = 0;
  uint8_t chassis_vehicle_state = 0;
  double chassis_v_mps = 0.0;
  double chassis_omega_radps = 0.0;
  int can_write_failures = 0;
  // e-stop line (debounced)
  bool estop_line = false;
  // operator
  Request request = Request::kNone;
  int64_t request_path_id = 0;  ///< 0: the latest
  PathView path;
  /// The loop's clock stopped (lockstep simulation): fault and stop.
  bool clock_stalled = false;
  // for the estimator (appended)
  int64_t gnss_epoch_utime_us = 0;   ///< receiver epoch of the fix, UTC [us]; 0 unknown
  bool gnss_gst_valid = false;
  double gnss_std_east_m = 0.0;      ///< GST 1-sigma [m]
  double gnss_std_north_m = 0.0;
  int64_t chassis_motion_time_ns = 0;  ///< last motion (speed) frame [ns]; 0: chassis_time_ns
};

/// Everything decided this cycle.
struct ControllerOutput {
  ControllerState state = ControllerState::kIdle;
  FaultReason fault = FaultReason::kNone;
  double v_mps = 0.0;
  double omega_radps = 0.0;
  bool enabled = false;          ///< false: the command is a stop (zero or decelerating)
  bool pose_valid = false;
  common::Se2 T_map_base;
  bool tracking_valid = false;   ///< the fields below come from this cycle's pure pursuit
  PurePursuitResult tracking;
  double heading_error_rad = 0.0;
  double speed_target_mps = 0.0;
  common::SegmentKind segment_kind = common::SegmentKind::kRow;
  int64_t path_id = 0;           ///< the path being (or last) followed
  StateEstimate estimate;        ///< the estimator's state this cycle (valid = false when off)
};

class Controller {
 public:
  explicit Controller(const ControllerConfig& config = {});
  /// One cycle. Allocation-free, never throws.
  ControllerOutput step(const ControllerInputs& in);

  ControllerState state() const { return state_; }
  FaultReason fault() const { return fault_; }
  const ControllerConfig& config() const { return config_; }
  const StateEstimator& estimator() const { return estimator_; }

 private:
  void handle_request(const ControllerInputs& in, bool estop, FaultReason loc, FaultReason chassis);
  void enter_fault(FaultReason reason);
  common::Se2 predict(const common::Se2& T, const ControllerInputs& in) const;
  void follow(const ControllerInputs& in, ControllerOutput& out);
  void controlled_stop(const ControllerInputs& in, ControllerOutput& out);
  void update_estimator(const ControllerInputs& in);

  ControllerConfig config_;
  PurePursuit pursuit_;
  LateralLqr lqr_;
  StateEstimator estimator_;
  int64_t last_position_time_ns_ = 0;
  int64_t last_heading_time_ns_ = 0;
  SpeedController speed_;
  ControllerState state_ = ControllerState::kIdle;
  FaultReason fault_ = FaultReason::kNone;
  int64_t path_id_ = 0;
  double v_prev_mps_ = 0.0;
  double omega_prev_radps_ = 0.0;
};

}  // namespace orchard::firmware
