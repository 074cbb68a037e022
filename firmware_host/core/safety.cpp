#include "firmware_host/core/safety.hpp"

namespace orchard::firmware {

const char* to_string(FaultReason reason) {
  switch (reason) {
    case FaultReason::kNone: return "";
    case FaultReason::kGnssStale: return "gnss stale";
    case FaultReason::kFixQuality: return "fix quality below minimum";
    case FaultReason::kHeadingMissing: return "heading missing";
    case FaultReason::kLateralError: return "lateral error above limit";
    case FaultReason::kChassisFeedbackLost: return "chassis feedback lost";
    case FaultReason::kChassisError: return "chassis reports exception";
    case FaultReason::kCanWriteFailed: return "can write failures";
    case FaultReason::kInvalidPath: return "invalid path";
    case FaultReason::kClockStalled: return "clock stalled";
    case FaultReason::kPositionUncertain: return "position uncertain";
    case FaultReason::kHeadingUncertain: return "heading uncertain";
  }
  return "unknown";
}

bool fix_quality_ok(int quality, const SafetyConfig& cfg) {
  // GGA quality is not ordered by goodness: 4 (RTK fixed) is best, 5 (float) next, then 2, 1.
  const auto rank = [](int q) {
    switch (q) {
      case 4: return 5;
      case 5: return 4;
      case 2: case 3: return 2;
      case 1: return 1;
      default: return 0;
    }
  };
  if (quality == 5 && cfg.allow_rtk_float) return true;
  return rank(quality) >= rank(cfg.min_fix_quality) && rank(quality) > 0;
}

namespace {
bool stale(int64_t now_ns, int64_t t_ns, double timeout_s) {
  return t_ns == 0 || static_cast<double>(now_ns - t_ns) * 1e-9 > timeout_s;
}
}  // namespace

FaultReason check_localisation(const SafetyInputs& in, const SafetyConfig& cfg, bool starting) {
  const bool backstop = in.estimate_used && !starting;
  const double gnss_timeout_s = backstop ? cfg.estimator_gnss_timeout_s : cfg.gnss_timeout_s;
  const double heading_timeout_s =
      backstop ? cfg.estimator_heading_timeout_s : cfg.heading_timeout_s;
  if (stale(in.now_ns, in.gnss_position_time_ns, gnss_timeout_s)) return FaultReason::kGnssStale;
  if (!fix_quality_ok(in.gnss_quality, cfg)) return FaultReason::kFixQuality;
  if (stale(in.now_ns, in.gnss_heading_time_ns, heading_timeout_s)) {
    return FaultReason::kHeadingMissing;
  }
  if (in.estimate_used) {
    if (!in.estimate_valid) return FaultReason::kGnssStale;
    // Not finite counts as above the limit.
    const double limit_m = in.gnss_quality == 5 && cfg.allow_rtk_float
                               ? cfg.max_position_sigma_float_m
                               : cfg.max_position_sigma_m;
    if (!(in.position_sigma_m <= limit_m)) return FaultReason::kPositionUncertain;
    if (!(in.heading_sigma_rad <= cfg.max_heading_sigma_rad)) return FaultReason::kHeadingUncertain;
  }
  return FaultReason::kNone;
}

FaultReason check_chassis(const SafetyInputs& in, const SafetyConfig& cfg, bool require_feedback) {
  if (in.can_write_failures >= cfg.max_can_write_failures) return FaultReason::kCanWriteFailed;
  if (in.chassis_time_ns == 0) {
    return require_feedback ? FaultReason::kChassisFeedbackLost : FaultReason::kNone;
  }
  if (stale(in.now_ns, in.chassis_time_ns, cfg.chassis_timeout_s)) {
    return FaultReason::kChassisFeedbackLost;
  }
  if (in.chassis_vehicle_state == 2) return FaultReason::kChassisError;
  return FaultReason::kNone;
}

}  // namespace orchard::firmware
