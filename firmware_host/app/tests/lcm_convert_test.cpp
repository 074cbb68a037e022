#include "firmware_host/app/lcm_convert.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace orchard::firmware {
namespace {

orchard::path_t make_path_msg(int n) {
  orchard::path_t m{};
  m.path_id = 42;
  m.frame = "map";
  m.num_samples = n;
  for (int i = 0; i < n; ++i) {
    m.x_m.push_back(i * 0.1);
    m.y_m.push_back(0.0);
    m.yaw_rad.push_back(0.0);
    m.curvature_radpm.push_back(0.0);
    m.speed_mps.push_back(1.0);
    m.s_m.push_back(i * 0.1);
    // (copies: the generated constants are declared, not defined, so they cannot bind to a
    // reference)
    const int8_t row = orchard::path_t::SEGMENT_ROW;
    const int8_t turn = orchard::path_t::SEGMENT_HEADLAND_TURN;
    m.segment_kind.push_back(i < n / 2 ? row : turn);
  }
  return m;
}

TEST(LcmConvert, PathRoundTrip) {
  std::string err;
  const auto p = to_core(make_path_msg(10), err);
  ASSERT_TRUE(p.has_value()) << err;
  EXPECT_EQ(p->size(), 10u);
  EXPECT_NEAR(p->length_m(), 0.9, 1e-12);
  EXPECT_EQ((*p)[9].kind, common::SegmentKind::kHeadlandTurn);
  EXPECT_FALSE(common::validate_path(*p).has_value());
}

TEST(LcmConvert, PathRejectsInconsistentArraysFrameAndKinds) {
  std::string err;
  auto m = make_path_msg(10);
  m.x_m.pop_back();
  EXPECT_FALSE(to_core(m, err).has_value());
  EXPECT_NE(err.find("num_samples"), std::string::npos);
  m = make_path_msg(10);
  m.frame = "odom";
  EXPECT_FALSE(to_core(m, err).has_value());
  m = make_path_msg(10);
  m.segment_kind[3] = 9;
  EXPECT_FALSE(to_core(m, err).has_value());
  m = make_path_msg(10);
  m.x_m[4] = NAN;  // converts, then validate_path refuses it
  const auto p = to_core(m, err);
  ASSERT_TRUE(p.has_value());
  EXPECT_TRUE(common::validate_path(*p).has_value());
}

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
  const auto m = to_status(s, {1, 2, 3, 4, 5}, 9);
  EXPECT_EQ(m.state, int8_t{orchard::controller_status_t::STATE_FAULT});
  EXPECT_EQ(m.fault_text, "chassis feedback lost");
  EXPECT_EQ(m.cycles, 100);
  EXPECT_EQ(m.gnss_sentences_bad, 2);
  EXPECT_EQ(m.can_frames_rx, 5);
}

}  // namespace
}  // namespace orchard::firmware
