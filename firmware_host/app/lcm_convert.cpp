#include "firmware_host/app/lcm_convert.hpp"

#include <cmath>

#include "common/angles.hpp"
#include "lcm_adapt/convert.hpp"

namespace orchard::firmware {

orchard::gnss_fix_t to_gnss_fix(const GnssFix& f, const ClockPair& clocks) {
  orchard::gnss_fix_t m{};
  m.utime = f.position_time_ns != 0 ? clocks.to_utime(f.position_time_ns) : 0;
  m.gnss_utime = f.gnss_utime_us;
  m.latitude_deg = f.latitude_deg;
  m.longitude_deg = f.longitude_deg;
  m.height_m = f.height_m;
  m.east_m = f.east_m;
  m.north_m = f.north_m;
  m.up_m = f.up_m;
  m.fix_quality = static_cast<int8_t>(f.position_valid ? f.quality : 0);
  m.satellites = static_cast<int16_t>(f.satellites);
  m.hdop = static_cast<float>(f.hdop);
  m.age_of_corrections_s = static_cast<float>(f.age_of_corrections_s);
  m.gst_valid = f.gst_valid;
  m.std_east_m = static_cast<float>(f.std_east_m);
  m.std_north_m = static_cast<float>(f.std_north_m);
  m.std_up_m = static_cast<float>(f.std_up_m);
  m.heading_valid = f.heading_valid;
  m.heading_true_deg = f.heading_true_deg;
  m.yaw_enu_rad = common::heading_deg_to_enu_yaw(f.heading_true_deg);
  m.velocity_valid = f.velocity_valid;
  m.speed_mps = f.speed_mps;
  m.course_true_deg = f.course_true_deg;
  m.height_source = static_cast<int8_t>(f.height_source);
  return m;
}

orchard::robot_pose_t to_robot_pose(const TelemetryRecord& r) {
  orchard::robot_pose_t m{};
  m.utime = r.wall_utime_us;
  m.x_m = r.out.T_map_base.x_m;
  m.y_m = r.out.T_map_base.y_m;
  m.z_m = r.gnss.up_m;
  m.yaw_rad = r.out.T_map_base.yaw_rad;
  m.v_mps = r.chassis.v_mps;
  m.omega_radps = r.chassis.omega_radps;
  m.std_x_m = r.gnss.gst_valid ? r.gnss.std_east_m : -1.0;
  m.std_y_m = r.gnss.gst_valid ? r.gnss.std_north_m : -1.0;
  m.std_yaw_rad = -1.0;  // the receiver does not report a heading sigma in NMEA
  m.source = orchard::robot_pose_t::SOURCE_RTK;
  const StateEstimate& e = r.out.estimate;
  if (e.valid) {  // the filtered pose and its covariance
    m.v_mps = e.v_mps;
    m.omega_radps = e.omega_radps;
    m.std_x_m = std::sqrt(e.cov_pose(0, 0));
    m.std_y_m = std::sqrt(e.cov_pose(1, 1));
    m.std_yaw_rad = std::sqrt(e.cov_pose(2, 2));
    m.estimated = 1;
    m.cov_xy_m2 = e.cov_pose(0, 1);
    m.cov_x_yaw_m_rad = e.cov_pose(0, 2);
    m.cov_y_yaw_m_rad = e.cov_pose(1, 2);
    m.position_sigma_m = e.position_sigma_m;
    m.speed_ratio = e.speed_ratio;
    m.icr_expansion = e.icr_expansion;
    m.icr_expansion_per_radps = e.icr_expansion_per_radps;
    m.sideslip_gain_s = e.sideslip_gain_s;
    m.gnss_latency_s = e.latency_s;
  }
  return m;
}

orchard::drive_cmd_t to_drive_cmd(const TelemetryRecord& r) {
  orchard::drive_cmd_t m{};
  m.utime = r.wall_utime_us;
  m.cycle = r.cycle;
  m.v_mps = r.out.v_mps;
  m.omega_radps = r.out.omega_radps;
  m.enabled = r.out.enabled;
  m.reason = static_cast<int8_t>(r.out.state);
  return m;
}

orchard::tracking_t to_tracking(const TelemetryRecord& r) {
  orchard::tracking_t m{};
  const PurePursuitResult& t = r.out.tracking;
  m.utime = r.wall_utime_us;
  m.cycle = r.cycle;
  m.path_id = r.out.path_id;
  m.s_m = t.projection.s_m;
  m.lateral_error_m = t.projection.lateral_error_m;
  m.heading_error_rad = r.out.heading_error_rad;
  m.lookahead_m = t.lookahead_m;
  m.lookahead_x_m = t.lookahead_point_m.x();
  m.lookahead_y_m = t.lookahead_point_m.y();
  m.curvature_cmd_radpm = t.curvature_radpm;
  m.integral_m_s = t.integral_m_s;
  m.v_cmd_mps = r.out.v_mps;
  m.omega_cmd_radps = r.out.omega_radps;
  m.segment_kind = static_cast<int8_t>(r.out.segment_kind);
  m.x_m = r.out.T_map_base.x_m;
  m.y_m = r.out.T_map_base.y_m;
  m.yaw_rad = r.out.T_map_base.yaw_rad;
  return m;
}

orchard::chassis_state_t to_chassis_state(const ChassisFeedback& fb, int64_t utime_us) {
  orchard::chassis_state_t m{};
  m.utime = utime_us;
  m.v_mps = fb.v_mps;
  m.omega_radps = fb.omega_radps;
  m.odom_left_m = fb.odom_left_m;
  m.odom_right_m = fb.odom_right_m;
  m.battery_v = fb.battery_v;
  m.vehicle_state = static_cast<int8_t>(fb.vehicle_state);
  m.control_mode = static_cast<int8_t>(fb.control_mode);
  m.error_bits = fb.error_bits;
  m.frames_received = static_cast<int32_t>(fb.frames_received);
  m.frames_rejected = static_cast<int32_t>(fb.frames_rejected);
  return m;
}

orchard::controller_status_t to_status(const LoopStatus& s, const StatusCounters& c,
                                       const BridgeStatus& b, int64_t utime_us) {
  orchard::controller_status_t m{};
  m.utime = utime_us;
  m.state = static_cast<int8_t>(s.state);
  m.fault_text = to_string(s.fault);
  m.path_id = s.path_id;
  lcm_adapt::set_loop_stats(m, s.stats);
  m.gnss_sentences_ok = c.gnss_ok;
  m.gnss_sentences_bad = c.gnss_bad;
  m.can_frames_tx = c.can.frames_tx;
  m.can_tx_errors = c.can.tx_errors;
  m.can_frames_rx = c.can.frames_rx;
  m.estop_active = s.estop_active;
  m.rx_path_id = b.assembly.path_id;
  m.rx_path_samples = b.assembly.total_samples;
  m.rx_path_length_m = b.assembly.length_m;
  m.rx_path_crc32 = b.assembly.crc32;
  m.rx_path_complete = b.assembly.complete;
  m.rx_path_missing_chunks = b.assembly.missing();
  m.rx_chunks_foreign = b.foreign_chunks;
  m.rx_resend_requests = b.resend_requests;
  m.request_refused = b.request_refused;
  if (b.rejects != nullptr) b.rejects->fill(m);
  return m;
}

}  // namespace orchard::firmware
