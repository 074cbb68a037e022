#include <gtest/gtest.h>

#include "firmware_host/drivers/agilex_protocol.hpp"
#include "firmware_host/drivers/chassis.hpp"
#include "firmware_host/drivers/estop.hpp"
#include "firmware_host/drivers/gnss_fix.hpp"

namespace orchard::firmware {
namespace {

constexpr int64_t kMs = 1'000'000;

TEST(Estop, PressSeenAtOnceReleaseAfterDebounce) {
  FakeEstop line;
  DebouncedEstop e(line, 0.02);
  EXPECT_FALSE(e.pressed(0));
  line.set_pressed(true);
  EXPECT_TRUE(e.pressed(1 * kMs));
  line.set_pressed(false);
  EXPECT_TRUE(e.pressed(10 * kMs));   // released 9 ms: still pressed
  line.set_pressed(true);             // bounce
  EXPECT_TRUE(e.pressed(12 * kMs));
  line.set_pressed(false);
  EXPECT_TRUE(e.pressed(31 * kMs));   // 19 ms since the bounce
  EXPECT_FALSE(e.pressed(33 * kMs));  // 21 ms: released
}

TEST(Estop, NoneAndMissingChip) {
  EXPECT_EQ(open_estop({})->describe(), "none");
  EXPECT_FALSE(open_estop({})->pressed_raw());
  EstopConfig cfg;
  cfg.chip = "orchard-no-such-gpiochip";
  EXPECT_THROW(open_estop(cfg), std::runtime_error);
}

TEST(AgilexChassis, EnableCommandAndFeedback) {
  AgilexChassis p;
  can_frame frames[4];
  ASSERT_EQ(p.enable_frames(frames, 4), 2);
  EXPECT_EQ(frames[0].can_id, 0x421u);
  EXPECT_EQ(frames[0].data[0], 0x01);
  EXPECT_EQ(frames[1].can_id, 0x441u);
  const can_frame cmd = p.motion_frame(0.5, -0.3);
  EXPECT_EQ(decode_motion_command(cmd)->linear_mps, 0.5);
  ChassisFeedback fb;
  EXPECT_TRUE(p.apply(encode_system_state({1, 1, 25.0, 0x10, 0}), 5, fb));
  EXPECT_TRUE(p.apply(encode_motion_state({0.4, 0.1, 0, 0}), 6, fb));
  EXPECT_TRUE(p.apply(encode_odometry({1.0, 1.1}), 7, fb));
  can_frame bad = encode_motion_state({});
  bad.can_dlc = 6;
  EXPECT_FALSE(p.apply(bad, 8, fb));
  EXPECT_EQ(fb.vehicle_state, 1);
  EXPECT_EQ(fb.error_bits, 0x10);
  EXPECT_DOUBLE_EQ(fb.v_mps, 0.4);
  EXPECT_DOUBLE_EQ(fb.odom_right_m, 1.1);
  EXPECT_EQ(fb.system_time_ns, 5);
  EXPECT_EQ(fb.latest_time_ns(), 6);
  EXPECT_EQ(fb.frames_received, 3);
  EXPECT_EQ(fb.frames_rejected, 1);
  EXPECT_THROW(make_chassis_protocol("canopen"), std::invalid_argument);
}

TEST(GnssFixBuilder, DateTimeAndPublishRules) {
  EXPECT_EQ(days_from_civil(1970, 1, 1), 0);
  EXPECT_EQ(days_from_civil(2022, 3, 29), 19080);  // date -d 2022-03-29 +%s / 86400
  GnssFixBuilder b;
  RmcSentence rmc;
  rmc.valid = rmc.speed_valid = rmc.date_valid = true;
  rmc.speed_mps = 1.25;
  rmc.day = 29;
  rmc.month = 3;
  rmc.year = 2022;
  EXPECT_FALSE(b.apply(rmc, 1));  // velocity only: not a control update
  GgaSentence gga;
  gga.position_valid = true;
  gga.quality = 4;
  gga.time.valid = true;
  gga.time.seconds_of_day = 2312.0;
  gga.latitude_deg = 37.07420;
  gga.longitude_deg = 117.91777;
  EXPECT_TRUE(b.apply(gga, 2));
  EXPECT_EQ(b.fix().gnss_utime_us, (19080LL * 86400 + 2312) * 1'000'000);
  EXPECT_DOUBLE_EQ(b.fix().speed_mps, 1.25);
  EXPECT_EQ(b.fix().position_time_ns, 2);
  HeadingSentence h;
  h.valid = false;
  EXPECT_FALSE(b.apply(h, 3));  // an invalid heading changes nothing
  EXPECT_FALSE(b.fix().heading_valid);
  gga.quality = 0;
  EXPECT_TRUE(b.apply(gga, 4));
  EXPECT_FALSE(b.fix().position_valid);  // quality 0: no position
}

/// A missing geoid separation comes from the site, else the height says it is orthometric.
TEST(GnssFixBuilder, HeightSourceNeverASilentZero) {
  const common::Datum datum{42.0956, -88.0340, 190.0};
  const auto gga = [](bool altitude, bool separation) {
    GgaSentence g;
    g.position_valid = true;
    g.quality = 4;
    g.latitude_deg = 42.0956;
    g.longitude_deg = -88.0340;
    g.altitude_valid = altitude;
    g.altitude_msl_m = 221.912;
    g.geoid_separation_valid = separation;
    g.geoid_separation_m = -33.9;
    return g;
  };
  GnssFixBuilder no_site(datum);
  no_site.apply(gga(true, true), 1);
  EXPECT_EQ(no_site.fix().height_source, HeightSource::kEllipsoidal);
  EXPECT_DOUBLE_EQ(no_site.fix().height_m, 221.912 - 33.9);
  EXPECT_NEAR(no_site.fix().up_m, 221.912 - 33.9 - 190.0, 1e-6);
  no_site.apply(gga(true, false), 2);
  EXPECT_EQ(no_site.fix().height_source, HeightSource::kOrthometric);
  EXPECT_DOUBLE_EQ(no_site.fix().height_m, 221.912);
  no_site.apply(gga(false, false), 3);
  EXPECT_EQ(no_site.fix().height_source, HeightSource::kNone);
  EXPECT_TRUE(no_site.fix().position_valid);  // the horizontal position is still used
  EXPECT_NEAR(no_site.fix().east_m, 0.0, 1e-6);
  EXPECT_NEAR(no_site.fix().up_m, 0.0, 1e-6);

  GnssFixBuilder site(datum, -34.05);
  site.apply(gga(true, false), 1);
  EXPECT_EQ(site.fix().height_source, HeightSource::kEllipsoidalSite);
  EXPECT_DOUBLE_EQ(site.fix().height_m, 221.912 - 34.05);
  site.apply(gga(true, true), 2);  // the receiver's own separation wins where it gives one
  EXPECT_EQ(site.fix().height_source, HeightSource::kEllipsoidal);
  EXPECT_DOUBLE_EQ(site.fix().height_m, 221.912 - 33.9);
}

}  // namespace
}  // namespace orchard::firmware
