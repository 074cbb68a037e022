#pragma once
/// Fault detection: which input condition forces a controlled stop. Pure functions of the
/// cycle's inputs and the configured limits.

#include <cstdint>
#include <optional>

namespace orchard::firmware {

/// Why the controller stopped. Values are stable (published as text).
enum class FaultReason : uint8_t {
  kNone = 0,
  kGnssStale,            ///< no position for longer than gnss_timeout_s
  kFixQuality,           ///< fix quality below the configured minimum
  kHeadingMissing,       ///< no valid dual-antenna heading within heading_timeout_s
  kLateralError,         ///< |lateral error| above max_lateral_error_m
  kChassisFeedbackLost,  ///< no 0x211/0x221 within chassis_timeout_s
  kChassisError,         ///< chassis reports vehicle state 2 (exception)
  kCanWriteFailed,       ///< consecutive CAN write failures above the limit
  kInvalidPath,          ///< NaN, empty, too long, jumps, or unknown path id
  kClockStalled,         ///< the loop's clock stopped moving (lockstep simulated time only)
  kPositionUncertain,    ///< the estimator's position sigma above max_position_sigma_m
  kHeadingUncertain,     ///< the estimator's heading sigma above max_heading_sigma_rad
};

/// Short human text of a fault ("gnss stale", ...).
const char* to_string(FaultReason reason);

struct SafetyConfig {
  double gnss_timeout_s = 0.5;        ///< [s] (5 epochs of a 10 Hz receiver)
  double heading_timeout_s = 0.5;     ///< [s]
  int min_fix_quality = 4;            ///< 4 RTK fixed; 5 (float) accepted when allow_rtk_float
  bool allow_rtk_float = false;
  double max_lateral_error_m = 1.5;   ///< [m]
  double chassis_timeout_s = 0.5;     ///< [s]
  int max_can_write_failures = 5;     ///< consecutive cycles
  /// With the state estimator: its 1-sigma position (largest axis) and heading limits decide;
  /// the age timeouts stay as a hard backstop, longer than without it (the filter carries the
  /// pose through short outages on the odometry) [s].
  double estimator_gnss_timeout_s = 2.0;
  double estimator_heading_timeout_s = 2.0;
  double max_position_sigma_m = 0.10;   ///< [m]
  /// The position limit while the fix is RTK float and allow_rtk_float is set (float sigma is
  /// about 0.3 m) [m].
  double max_position_sigma_float_m = 0.5;
  double max_heading_sigma_rad = 0.035; ///< [rad] (2 deg)
};

/// What the safety check looks at, per cycle.
struct SafetyInputs {
  int64_t now_ns = 0;
  int64_t gnss_position_time_ns = 0;  ///< 0 never
  int64_t gnss_heading_time_ns = 0;
  int gnss_quality = 0;
  int64_t chassis_time_ns = 0;        ///< latest 0x211/0x221 [ns], 0 never
  uint8_t chassis_vehicle_state = 0;
  int can_write_failures = 0;         ///< consecutive
  bool estimate_used = false;         ///< the checks below apply (the estimator is on)
  bool estimate_valid = false;        ///< initialised from a position and a heading
  double position_sigma_m = 0.0;      ///< [m]
  double heading_sigma_rad = 0.0;     ///< [rad]
};

/// True when `quality` is good enough under the config (4 always; 5 only when allowed; any
/// other value must be >= min_fix_quality and not 5/6+ unless min is lower).
bool fix_quality_ok(int quality, const SafetyConfig& cfg);

/// The first fault among the localisation checks (GNSS stale, quality, heading; with the
/// estimator its position and heading sigmas).
/// `starting`: the check for a START, which keeps the strict age timeouts (gnss_timeout_s,
/// heading_timeout_s) with the estimator too: the robot does not set off on dead reckoning.
FaultReason check_localisation(const SafetyInputs& in, const SafetyConfig& cfg,
                               bool starting = false);
/// The first fault among the chassis checks (feedback lost, exception, CAN writes).
/// `require_feedback`: a never-seen chassis counts as lost.
FaultReason check_chassis(const SafetyInputs& in, const SafetyConfig& cfg, bool require_feedback);

}  // namespace orchard::firmware
