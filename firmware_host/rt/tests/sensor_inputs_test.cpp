#include "firmware_host/rt/sensor_inputs.hpp"

#include <gtest/gtest.h>

namespace orchard::firmware {
namespace {

/// An RTK-fixed receiver state with position, heading and position errors.
GnssFix rtk_fix() {
  return {.position_time_ns = 5'000, .heading_time_ns = 6'000,
          .gnss_utime_us = 1'700'000'000'000'000, .position_valid = true,
          .east_m = 12.5, .north_m = -3.25, .quality = 4,
          .gst_valid = true, .std_east_m = 0.012, .std_north_m = 0.015,
          .heading_valid = true, .heading_true_deg = 87.0};
}

TEST(SensorInputs, ValidFixReachesTheController) {
  ControllerInputs in;
  set_gnss_inputs(rtk_fix(), in);
  EXPECT_EQ(in.gnss_position_time_ns, 5'000);
  EXPECT_EQ(in.gnss_heading_time_ns, 6'000);
  EXPECT_EQ(in.gnss_quality, 4);
  EXPECT_DOUBLE_EQ(in.antenna_east_m, 12.5);
  EXPECT_DOUBLE_EQ(in.antenna_north_m, -3.25);
  EXPECT_DOUBLE_EQ(in.heading_true_deg, 87.0);
  EXPECT_EQ(in.gnss_epoch_utime_us, 1'700'000'000'000'000);
  EXPECT_TRUE(in.gnss_gst_valid);
  EXPECT_DOUBLE_EQ(in.gnss_std_east_m, 0.012);
  EXPECT_DOUBLE_EQ(in.gnss_std_north_m, 0.015);
}

// An invalid position or heading must look never-seen (time 0) so the controller's freshness
// check refuses it, whatever receive time the fix still carries from an earlier sentence.
TEST(SensorInputs, InvalidPositionOrHeadingLooksNeverSeen) {
  GnssFix f = rtk_fix();
  f.position_valid = false;
  ControllerInputs in;
  set_gnss_inputs(f, in);
  EXPECT_EQ(in.gnss_position_time_ns, 0);
  EXPECT_EQ(in.gnss_heading_time_ns, 6'000);
  f = rtk_fix();
  f.heading_valid = false;
  set_gnss_inputs(f, in);
  EXPECT_EQ(in.gnss_position_time_ns, 5'000);
  EXPECT_EQ(in.gnss_heading_time_ns, 0);
}

TEST(SensorInputs, ChassisFeedbackTimeIsTheLatestOfSystemAndMotion) {
  ChassisFeedback fb{.system_time_ns = 900, .motion_time_ns = 700, .vehicle_state = 1,
                     .v_mps = 0.8, .omega_radps = -0.1};
  ControllerInputs in;
  set_chassis_inputs(fb, in);
  EXPECT_EQ(in.chassis_time_ns, 900);
  EXPECT_EQ(in.chassis_motion_time_ns, 700);
  EXPECT_EQ(in.chassis_vehicle_state, 1);
  EXPECT_DOUBLE_EQ(in.chassis_v_mps, 0.8);
  EXPECT_DOUBLE_EQ(in.chassis_omega_radps, -0.1);
  fb.motion_time_ns = 1'200;
  set_chassis_inputs(fb, in);
  EXPECT_EQ(in.chassis_time_ns, 1'200);
}

}  // namespace
}  // namespace orchard::firmware
