#pragma once
/// Converters between LCM messages and the controller's values. Free functions, tested alone.

#include <orchard/chassis_state_t.hpp>
#include <orchard/controller_status_t.hpp>
#include <orchard/drive_cmd_t.hpp>
#include <orchard/gnss_fix_t.hpp>
#include <orchard/robot_pose_t.hpp>
#include <orchard/tracking_t.hpp>

#include <optional>
#include <string>

#include "common/path.hpp"
#include "firmware_host/rt/control_loop.hpp"
#include "lcm_adapt/path_chunks.hpp"
#include "lcm_adapt/reject_counters.hpp"

namespace orchard::firmware {

/// Monotonic [ns] to wall-clock microseconds, given one simultaneous reading of both clocks.
struct ClockPair {
  int64_t mono_ns = 0;
  int64_t wall_utime_us = 0;
  int64_t to_utime(int64_t t_mono_ns) const {
    return wall_utime_us - (mono_ns - t_mono_ns) / 1000;
  }
};

orchard::gnss_fix_t to_gnss_fix(const GnssFix& fix, const ClockPair& clocks);
orchard::robot_pose_t to_robot_pose(const TelemetryRecord& rec);
orchard::drive_cmd_t to_drive_cmd(const TelemetryRecord& rec);
orchard::tracking_t to_tracking(const TelemetryRecord& rec);
orchard::chassis_state_t to_chassis_state(const ChassisFeedback& fb, int64_t utime_us);

/// Counters the status adds to the loop's own summary: the GNSS reader's sentence counts and
/// the CAN transport's own counters (taken whole, not copied field by field).
struct StatusCounters {
  int64_t gnss_ok = 0;   ///< NMEA sentences accepted
  int64_t gnss_bad = 0;  ///< NMEA sentences refused (checksum, malformed)
  CanCounters can;
};
/// What the LCM bridge itself knows: path delivery and rejected messages.
struct BridgeStatus {
  lcm_adapt::AssemblyState assembly;
  int64_t foreign_chunks = 0;
  int64_t resend_requests = 0;
  std::string request_refused;                       ///< "" when none
  const lcm_adapt::RejectCounters* rejects = nullptr;
};
orchard::controller_status_t to_status(const LoopStatus& s, const StatusCounters& c,
                                       const BridgeStatus& b, int64_t utime_us);

}  // namespace orchard::firmware
