#pragma once
// One filled-in instance of every orchard message, shared by the round-trip test and the
// publisher that the Java decode check listens to.

#include <orchard/chassis_state_t.hpp>
#include <orchard/control_request_t.hpp>
#include <orchard/controller_status_t.hpp>
#include <orchard/drive_cmd_t.hpp>
#include <orchard/gnss_fix_t.hpp>
#include <orchard/grid_map_t.hpp>
#include <orchard/mapper_status_t.hpp>
#include <orchard/path_t.hpp>
#include <orchard/plan_request_t.hpp>
#include <orchard/planner_status_t.hpp>
#include <orchard/point_cloud_t.hpp>
#include <orchard/robot_pose_t.hpp>
#include <orchard/path_chunk_t.hpp>
#include <orchard/path_request_t.hpp>
#include <orchard/sim_clock_ack_t.hpp>
#include <orchard/sim_clock_t.hpp>
#include <orchard/tracking_t.hpp>

namespace orchard::test {

inline gnss_fix_t sample(gnss_fix_t m) {
  m.utime = 1001; m.latitude_deg = 37.0742; m.longitude_deg = 117.91777; m.height_m = 21.5;
  m.east_m = 1.25; m.north_m = -3.5; m.up_m = 0.1; m.fix_quality = 4; m.satellites = 23;
  m.hdop = 0.6f; m.gst_valid = true; m.std_east_m = 0.011f; m.heading_valid = true;
  m.heading_true_deg = 271.25; m.yaw_enu_rad = 3.12; m.speed_mps = 1.0; m.course_true_deg = 271.0;
  m.height_source = gnss_fix_t::HEIGHT_ELLIPSOIDAL_SITE;
  return m;
}
inline chassis_state_t sample(chassis_state_t m) {
  m.utime = 1002; m.v_mps = 0.98; m.omega_radps = -0.02; m.odom_left_m = 10.5;
  m.odom_right_m = 10.7; m.battery_v = 48.3; m.vehicle_state = 0; m.control_mode = 1;
  m.error_bits = 0x40;
  return m;
}
inline drive_cmd_t sample(drive_cmd_t m) {
  m.utime = 1003; m.cycle = 77; m.v_mps = 1.0; m.omega_radps = 0.15; m.enabled = true;
  m.reason = 1;
  return m;
}
inline robot_pose_t sample(robot_pose_t m) {
  m.utime = 1004; m.x_m = 5.0; m.y_m = 6.0; m.yaw_rad = 0.5; m.v_mps = 1.0;
  m.source = robot_pose_t::SOURCE_RTK;
  return m;
}
inline path_t sample(path_t m) {
  m.utime = 1005; m.path_id = 9; m.frame = "map"; m.num_samples = 3;
  m.x_m = {0, 1, 2}; m.y_m = {0, 0.1, 0.2}; m.yaw_rad = {0, 0.1, 0.1};
  m.curvature_radpm = {0, 0.05, 0}; m.speed_mps = {1, 1, 0}; m.s_m = {0, 1.005, 2.01};
  m.segment_kind = {path_t::SEGMENT_ROW, path_t::SEGMENT_HEADLAND_TURN, path_t::SEGMENT_TRANSIT};
  return m;
}
inline tracking_t sample(tracking_t m) {
  m.utime = 1006; m.cycle = 77; m.path_id = 9; m.s_m = 1.5; m.lateral_error_m = -0.012;
  m.heading_error_rad = 0.01; m.lookahead_m = 2.0; m.v_cmd_mps = 1.0; m.segment_kind = 1;
  return m;
}
inline controller_status_t sample(controller_status_t m) {
  m.utime = 1007; m.state = controller_status_t::STATE_FAULT; m.fault_text = "gnss stale";
  m.cycles = 5000; m.overruns = 1; m.rate_hz = 50; m.jitter_p99_us = 85.0;
  return m;
}
inline control_request_t sample(control_request_t m) {
  m.utime = 1008; m.command = control_request_t::CMD_START; m.path_id = 9;
  return m;
}
inline plan_request_t sample(plan_request_t m) {
  m.utime = 1009; m.request_id = 3; m.mode = plan_request_t::MODE_COVERAGE; m.start_x_m = 1;
  m.first_lane = 0; m.last_lane = -1; m.smooth = true; m.speed_mps = 1.0;
  return m;
}
inline planner_status_t sample(planner_status_t m) {
  m.utime = 1010; m.request_id = 3; m.path_id = 9; m.success = true; m.message = "ok";
  m.length_m = 123.4; m.lanes_covered = 4; m.lanes_requested = 5; m.num_skipped = 1;
  m.skipped_lanes = {2}; m.skipped_reasons = {"turn from lane 1: bulb turn hits an obstacle"};
  m.turn_summary = "3 u_turn";
  return m;
}
inline grid_map_t sample(grid_map_t m) {
  m.utime = 1011; m.frame = "map"; m.resolution_m = 0.1; m.origin_x_m = -1; m.origin_y_m = -2;
  m.width = 3; m.height = 2; m.num_cells = 6; m.cells = {-1, 0, 100, 0, 0, 50};
  return m;
}
inline point_cloud_t sample(point_cloud_t m) {
  m.utime = 1012; m.scan_id = 4; m.sensor = "os1-64"; m.rows = 1; m.cols = 2; m.num_points = 2;
  m.x = {1.f, 2.f}; m.y = {0.f, 1.f}; m.z = {-1.f, 0.5f}; m.intensity = {10.f, 20.f};
  m.ring = {0, 0}; m.time_offset_s = {0.f, 0.05f}; m.pose_valid = true;
  m.pose_quat_wxyz[0] = 1.0;
  return m;
}
inline sim_clock_t sample(sim_clock_t m) {
  m.utime = 1014; m.tick = 12; m.serial_bytes = 4096; m.can_frames = 30; m.period_s = 0.02;
  return m;
}
inline sim_clock_ack_t sample(sim_clock_ack_t m) {
  m.utime = 1014; m.tick = 12; m.client = "orchard-controller"; m.can_frames = 25;
  return m;
}
inline path_chunk_t sample(path_chunk_t m) {
  m.utime = 1015; m.path_id = 9; m.frame = "map"; m.total_samples = 3; m.chunk_samples = 2;
  m.chunk_count = 2; m.chunk_index = 1; m.path_crc32 = 0xCBF43926; m.num_samples = 1;
  m.x_m = {1.5}; m.y_m = {-2.0}; m.yaw_rad = {0.25}; m.curvature_radpm = {0.1};
  m.speed_mps = {0.8}; m.s_m = {0.1}; m.segment_kind = {0};
  return m;
}
inline path_request_t sample(path_request_t m) {
  m.utime = 1016; m.path_id = 9; m.chunk_count = 4; m.num_missing = 2; m.missing = {1, 3};
  return m;
}
inline mapper_status_t sample(mapper_status_t m) {
  m.utime = 1013; m.frames = 100; m.keyframes = 20; m.loops_accepted = 2; m.message = "mapping";
  return m;
}

}  // namespace orchard::test
