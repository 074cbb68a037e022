#include "firmware_host/app/lcm_convert.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace orchard::firmware {
namespace {

TEST(LcmConvert, TelemetryFields) {
  TelemetryRecord r;
  r.cycle = 17;
  r.wall_utime_us = 1'000'000;
  r.out.state = ControllerState::kFollowing;
  r.out.v_mps = 0.8;
  r.out.omega_radps = -0.1;
  r.out.enabled = true;
  r.out.path_id = 42;
  r.out.T_map_base = {1.0, 2.0, 0.5};
  r.out.tracking.projection.lateral_error_m = 0.03;
  r.out.tracking.lookahead_m = 1.8;
  r.chassis.v_mps = 0.79;
  const auto d = to_drive_cmd(r);
  EXPECT_EQ(d.cycle, 17);
  EXPECT_EQ(d.reason, 1);
  EXPECT_TRUE(d.enabled);
  const auto t = to_tracking(r);
  EXPECT_DOUBLE_EQ(t.lateral_error_m, 0.03);
  EXPECT_DOUBLE_EQ(t.lookahead_m, 1.8);
  EXPECT_EQ(t.path_id, 42);
  const auto pose = to_robot_pose(r);
  EXPECT_DOUBLE_EQ(pose.x_m, 1.0);
  EXPECT_DOUBLE_EQ(pose.yaw_rad, 0.5);
  EXPECT_DOUBLE_EQ(pose.v_mps, 0.79);
  EXPECT_EQ(pose.source, int8_t{orchard::robot_pose_t::SOURCE_RTK});
  EXPECT_EQ(pose.estimated, 0);
}

TEST(LcmConvert, RobotPoseCarriesTheEstimatorsCovariance) {
  TelemetryRecord r;
  r.out.estimate.valid = true;
  r.out.estimate.cov_pose << 4e-4, 1e-4, 2e-5, 1e-4, 9e-4, 3e-5, 2e-5, 3e-5, 1e-6;
  r.out.estimate.position_sigma_m = 0.031;
  r.out.estimate.v_mps = 0.97;
  r.out.estimate.icr_expansion = 1.1;
  r.out.estimate.latency_s = 0.03;
  const auto pose = to_robot_pose(r);
  EXPECT_EQ(pose.estimated, 1);
  EXPECT_NEAR(pose.std_x_m, 0.02, 1e-12);
  EXPECT_NEAR(pose.std_y_m, 0.03, 1e-12);
  EXPECT_NEAR(pose.std_yaw_rad, 1e-3, 1e-12);
  EXPECT_DOUBLE_EQ(pose.cov_xy_m2, 1e-4);
  EXPECT_DOUBLE_EQ(pose.cov_y_yaw_m_rad, 3e-5);
  EXPECT_DOUBLE_EQ(pose.position_sigma_m, 0.031);
  EXPECT_DOUBLE_EQ(pose.v_mps, 0.97);
  EXPECT_DOUBLE_EQ(pose.icr_expansion, 1.1);
  EXPECT_DOUBLE_EQ(pose.gnss_latency_s, 0.03);
}

TEST(LcmConvert, GnssFixTimesAndHeading) {
  GnssFix f;
  f.position_valid = true;
  f.quality = 4;
  f.position_time_ns = 5'000'000'000;
  f.heading_valid = true;
  f.heading_true_deg = 0.0;  // north
  const ClockPair c{6'000'000'000, 1'700'000'000'000'000};
  const auto m = to_gnss_fix(f, c);
  EXPECT_EQ(m.utime, 1'700'000'000'000'000 - 1'000'000);  // 1 s before "now"
  EXPECT_EQ(m.fix_quality, 4);
  EXPECT_NEAR(m.yaw_enu_rad, M_PI / 2, 1e-12);
}

TEST(LcmConvert, StatusCarriesFaultText) {
  LoopStatus s;
  s.state = ControllerState::kFault;
  s.fault = FaultReason::kChassisFeedbackLost;
  s.stats.cycles = 100;
  lcm_adapt::RejectCounters rejects;
  rejects.count("PATH", "path_t: frame at byte 24 string length 0 outside [1, 4097]");
  rejects.count("PATH", "again");
  BridgeStatus b;
  b.assembly.path_id = 7;
  b.assembly.total_samples = 5000;
  b.assembly.chunk_count = 5;
  b.assembly.chunks_received = 3;
  b.request_refused = "START refused";
  b.rejects = &rejects;
  CanCounters can;
  can.frames_tx = 3;
  can.tx_errors = 4;
  can.frames_rx = 5;
  can.bus_off = 6;  // the status has no field for it
  const auto m = to_status(s, {1, 2, can}, b, 9);
  EXPECT_EQ(m.rx_path_id, 7);
  EXPECT_EQ(m.rx_path_missing_chunks, 2);
  EXPECT_FALSE(m.rx_path_complete);
  EXPECT_EQ(m.request_refused, "START refused");
  ASSERT_EQ(m.num_reject_channels, 1);
  EXPECT_EQ(m.reject_channel[0], "PATH");
  EXPECT_EQ(m.reject_count[0], 2);
  EXPECT_EQ(m.last_reject, "PATH: again");
  EXPECT_EQ(m.state, int8_t{orchard::controller_status_t::STATE_FAULT});
  EXPECT_EQ(m.fault_text, "chassis feedback lost");
  EXPECT_EQ(m.cycles, 100);
  EXPECT_EQ(m.gnss_sentences_ok, 1);
  EXPECT_EQ(m.gnss_sentences_bad, 2);
  EXPECT_EQ(m.can_frames_tx, 3);
  EXPECT_EQ(m.can_tx_errors, 4);
  EXPECT_EQ(m.can_frames_rx, 5);
}

}  // namespace
}  // namespace orchard::firmware
