#include "tools/replay/lcm_decode.hpp"
#include "lcm_log/testing/drive_log.hpp"

#include <gtest/gtest.h>
#include <orchard/drive_cmd_t.hpp>
#include <orchard/gnss_fix_t.hpp>
#include <orchard/path_t.hpp>
#include <orchard_lcm/channels.hpp>

#include <cmath>

#include "lcm_adapt/encode.hpp"

namespace orchard::replay {
namespace {

using lcm_log::testing::drive_log;

TEST(Decode, MissingChannelsAreNamedAndBadMessagesCounted) {
  std::vector<std::size_t> offsets;
  std::vector<uint8_t> bytes = drive_log(5, &offsets);
  const std::vector<uint8_t> junk{1, 2, 3};
  const std::size_t junk_offset = bytes.size();
  append_event(bytes, 5, 2'000'000, channels::kPath, junk);
  const RunLog run = decode_run(parse_event_log(bytes));
  EXPECT_EQ(run.drive.size(), 5u);
  EXPECT_NEAR(run.drive[2].t_s, 0.04, 1e-9);
  EXPECT_DOUBLE_EQ(run.drive[2].v_mps, 0.02);
  ASSERT_EQ(run.decode_errors.size(), 1u);
  EXPECT_NE(run.decode_errors[0].find("at byte " + std::to_string(junk_offset)),
            std::string::npos);
  EXPECT_NE(run.decode_errors[0].find("PATH: path_t"), std::string::npos)  // lcm_adapt's reason
      << run.decode_errors[0];
  const auto missing = missing_channels(run, Task::kIdentify);
  ASSERT_EQ(missing.size(), 1u);
  EXPECT_EQ(missing[0], "SIM_TRUTH|GNSS_FIX|CHASSIS_STATE");
  const auto missing_score = missing_channels(run, Task::kScore);
  EXPECT_EQ(missing_score.size(), 3u);  // PATH did not decode, so it is missing too
}

TEST(Decode, PathRoundTrip) {
  orchard::path_t p{};
  p.path_id = 7;
  p.num_samples = 3;
  p.x_m = {0, 1, 2};
  p.y_m = {0, 0, 0};
  p.yaw_rad = {0, 0, 0};
  p.curvature_radpm = {0, 0, 0};
  p.speed_mps = {1, 1, 1};
  p.s_m = {0, 1, 2};
  p.segment_kind = {0, 1, 1};
  std::vector<uint8_t> b(static_cast<std::size_t>(p.getEncodedSize()));
  p.encode(b.data(), 0, static_cast<int>(b.size()));
  std::vector<uint8_t> bytes;
  append_event(bytes, 0, 5, channels::kPath, b);
  const RunLog run = decode_run(parse_event_log(bytes));
  ASSERT_NE(run.tracked_path(), nullptr);
  EXPECT_EQ(run.tracked_path()->size(), 3u);
  EXPECT_EQ((*run.tracked_path())[2].kind, common::SegmentKind::kHeadlandTurn);
  EXPECT_DOUBLE_EQ(run.tracked_path()->length_m(), 2.0);
}

// Every channel is read through lcm_adapt's validated decode: a GNSS_FIX whose position is not
// finite is refused with lcm_adapt's reason and kept out of the run; a good one is kept.
TEST(Decode, ValidatedDecodeRefusesANonFiniteFix) {
  std::vector<uint8_t> bytes;
  orchard::gnss_fix_t f{};
  f.utime = 1'000'000;
  f.east_m = 3.0;
  f.north_m = -2.0;
  f.fix_quality = 4;
  f.gst_valid = 1;
  f.std_east_m = 0.25f;
  f.std_north_m = 0.5f;
  f.heading_valid = 0;
  f.yaw_enu_rad = 1.0;  // not valid: must not be taken
  f.velocity_valid = 1;
  f.speed_mps = 0.75;
  append_event(bytes, 0, 1'000'000, channels::kGnssFix, lcm_adapt::encode_message(f));
  f.east_m = std::nan("");
  append_event(bytes, 1, 1'100'000, channels::kGnssFix, lcm_adapt::encode_message(f));
  const RunLog run = decode_run(parse_event_log(bytes));
  ASSERT_EQ(run.gnss.size(), 1u);
  const GnssSample& g = run.gnss[0];
  EXPECT_EQ(g.antenna_map_m, Eigen::Vector2d(3.0, -2.0));
  EXPECT_EQ(g.fix_quality, 4);
  ASSERT_TRUE(g.std_m.has_value());
  EXPECT_EQ(*g.std_m, Eigen::Vector2d(0.25, 0.5));
  EXPECT_FALSE(g.yaw_enu_rad.has_value());  // heading_valid = 0
  ASSERT_TRUE(g.speed_mps.has_value());
  EXPECT_DOUBLE_EQ(*g.speed_mps, 0.75);
  ASSERT_EQ(run.decode_errors.size(), 1u);
  EXPECT_NE(run.decode_errors[0].find("GNSS_FIX: gnss_fix_t: map-frame position is not finite"),
            std::string::npos)
      << run.decode_errors[0];
}

}  // namespace
}  // namespace orchard::replay
