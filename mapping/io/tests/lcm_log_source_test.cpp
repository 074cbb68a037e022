#include <gtest/gtest.h>

#include <lcm/lcm-cpp.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>

#include "mapping/io/lcm_convert.hpp"
#include "mapping/io/lcm_log_source.hpp"
#include "error_of.hpp"
#include "tests/support/test_dir.hpp"

namespace orchard::mapping::io {
namespace {

namespace fs = std::filesystem;

template <class Msg>
std::vector<std::uint8_t> encoded(const Msg& msg) {
  std::vector<std::uint8_t> buf(static_cast<std::size_t>(msg.getEncodedSize()));
  msg.encode(buf.data(), 0, static_cast<int>(buf.size()));
  return buf;
}

void write_raw(lcm::LogFile& log, const std::string& channel, std::vector<std::uint8_t> bytes,
               std::int64_t t = 0) {
  lcm::LogEvent ev{};
  ev.timestamp = t;
  ev.channel = channel;
  ev.datalen = static_cast<std::int32_t>(bytes.size());
  ev.data = bytes.data();
  log.writeEvent(&ev);
}

template <class Msg>
void write_event(lcm::LogFile& log, const std::string& channel, const Msg& msg, std::int64_t t) {
  write_raw(log, channel, encoded(msg), t);
}

/// A log `name` in the test's folder, its events written by `write(log)`; closed on return.
template <class Write>
std::string write_log(const test_support::TestDir& dir, const std::string& name, Write write) {
  const std::string path = dir.file(name);
  lcm::LogFile log(path, "w");
  write(log);
  return path;
}

LidarFrame small_frame(std::int64_t id) {
  LidarFrame f;
  f.index = id;
  f.utime_us = 1000 + id;
  f.sensor = "os1-64";
  f.rows = 64;
  f.points_m = {{1, 0, 0}, {0, 2, 0}, {std::numeric_limits<float>::quiet_NaN(), 0, 0}};
  f.intensity = {1, 2, 3};
  f.ring = {0, 1, 2};
  f.time_offset_s = {0, 0.01f, 0.02f};
  f.T_map_sensor = Eigen::Isometry3d(Eigen::Translation3d(3, 4, 1));
  return f;
}

TEST(LcmLogSource, ReadsLidarGnssAndTruthAndSkipsBadMessages) {
  const test_support::TestDir test_dir;
  const std::string path = write_log(test_dir, "test.lcmlog", [](lcm::LogFile& log) {
    orchard::gnss_fix_t fix{};
    fix.utime = 5;
    fix.east_m = 10;
    fix.north_m = 20;
    fix.up_m = 1;
    fix.fix_quality = 4;
    fix.gst_valid = true;
    fix.std_east_m = 0.01f;
    fix.std_north_m = 0.015f;
    fix.std_up_m = 0.03f;
    write_event(log, "GNSS_FIX", fix, 5);
    write_event(log, "LIDAR_POINTS", to_message(small_frame(1)), 10);
    write_raw(log, "LIDAR_POINTS", {1, 2, 3, 4, 5});  // not a point_cloud_t
    orchard::robot_pose_t truth{};
    truth.x_m = 7;
    write_event(log, "SIM_TRUTH", truth, 11);
    orchard::point_cloud_t empty = to_message(LidarFrame{});
    write_event(log, "LIDAR_POINTS", empty, 12);
    write_event(log, "LIDAR_POINTS", to_message(small_frame(2)), 20);
  });
  LcmLogSource src(path);
  auto f1 = src.next();
  ASSERT_TRUE(f1);
  EXPECT_EQ(f1->index, 1);
  ASSERT_EQ(f1->size(), 3u);
  EXPECT_FLOAT_EQ(f1->points_m[1].y(), 2.0f);
  EXPECT_EQ(f1->ring[2], 2);
  ASSERT_TRUE(f1->T_map_sensor);
  EXPECT_DOUBLE_EQ(f1->T_map_sensor->translation().x(), 3.0);
  const auto gnss = src.take_gnss();
  ASSERT_EQ(gnss.size(), 1u);
  EXPECT_DOUBLE_EQ(gnss[0].p_enu_m.y(), 20.0);
  EXPECT_NEAR(gnss[0].std_enu_m.y(), 0.015, 1e-6);
  auto f2 = src.next();
  ASSERT_TRUE(f2);
  EXPECT_EQ(f2->index, 2);
  EXPECT_FALSE(src.next());
  EXPECT_EQ(src.stats().skipped.at("decode_error"), 1);
  EXPECT_EQ(src.stats().skipped.at("empty_scan"), 1);
  ASSERT_EQ(src.truth().size(), 1u);
  EXPECT_DOUBLE_EQ(src.truth()[0].x_m, 7.0);
  EXPECT_DOUBLE_EQ(src.progress(), 1.0);
}

/// `msg` encoded, with the big-endian int32 at byte `at` (counted from the end) replaced.
template <class Msg>
std::vector<std::uint8_t> with_count_from_end(const Msg& msg, std::size_t at, std::int32_t count) {
  std::vector<std::uint8_t> buf = encoded(msg);
  const auto u = static_cast<std::uint32_t>(count);
  for (int k = 0; k < 4; ++k) buf[buf.size() - at + k] = static_cast<std::uint8_t>(u >> (24 - 8 * k));
  return buf;
}

// Messages go through lcm_adapt's validated decode: a hostile array count is refused before
// anything is allocated, a non-finite GNSS position (which lcm-gen's decode accepts) is refused
// too, and every refusal is counted on its channel and summed up in a warning at the end.
TEST(LcmLogSource, RejectsAreCountedPerChannelWithTheAdaptersReason) {
  const test_support::TestDir test_dir;
  const std::string path = write_log(test_dir, "rejects.lcmlog", [](lcm::LogFile& log) {
    orchard::gnss_fix_t nan_fix{};
    nan_fix.east_m = std::numeric_limits<double>::quiet_NaN();
    write_event(log, "GNSS_FIX", nan_fix, 1);
    orchard::gnss_fix_t fix{};
    fix.east_m = 3;
    write_event(log, "GNSS_FIX", fix, 2);
    std::vector<std::uint8_t> cut = encoded(orchard::robot_pose_t{});
    cut.resize(cut.size() / 2);
    write_raw(log, "SIM_TRUTH", cut);
    // num_points := INT_MAX in a message of no points (the count precedes the empty arrays and
    // the 57 bytes of pose_valid, pose_xyz_m, pose_quat_wxyz).
    write_raw(log, "LIDAR_POINTS", with_count_from_end(to_message(LidarFrame{}), 57 + 4, 0x7fffffff));
    write_event(log, "LIDAR_POINTS", to_message(small_frame(1)), 10);
  });
  LcmLogSource src(path);
  const auto f = src.next();
  ASSERT_TRUE(f);
  EXPECT_EQ(f->index, 1);
  EXPECT_FALSE(src.next());
  const auto gnss = src.take_gnss();
  ASSERT_EQ(gnss.size(), 1u);
  EXPECT_DOUBLE_EQ(gnss[0].p_enu_m.x(), 3.0);
  EXPECT_TRUE(src.truth().empty());
  EXPECT_EQ(src.rejects().on("GNSS_FIX"), 1);
  EXPECT_EQ(src.rejects().on("SIM_TRUTH"), 1);
  EXPECT_EQ(src.rejects().on("LIDAR_POINTS"), 1);
  EXPECT_EQ(src.rejects().total(), 3);
  EXPECT_EQ(src.stats().skipped.at("decode_error"), 1);
  const std::vector<std::string> warnings = src.take_warnings();
  const auto said = [&](const std::string& text) {
    return std::any_of(warnings.begin(), warnings.end(),
                       [&](const std::string& w) { return w.find(text) != std::string::npos; });
  };
  EXPECT_TRUE(said("not finite")) << ::testing::PrintToString(warnings);
  EXPECT_TRUE(said("event 3 at byte")) << ::testing::PrintToString(warnings);
  EXPECT_TRUE(said("3 message(s) did not decode and were skipped: GNSS_FIX 1 LIDAR_POINTS 1 SIM_TRUTH 1"))
      << ::testing::PrintToString(warnings);
}

TEST(LcmLogSource, LogWithoutLidarIsAClearError) {
  const test_support::TestDir test_dir;
  const std::string path = write_log(test_dir, "nolidar.lcmlog", [](lcm::LogFile& log) {
    write_event(log, "GNSS_FIX", orchard::gnss_fix_t{}, 1);
  });
  LcmLogSource src(path);
  const std::string m = testing::runtime_error_of([&] { (void)src.next(); });
  EXPECT_NE(m.find("no LIDAR_POINTS"), std::string::npos) << m;
  EXPECT_NE(m.find("GNSS_FIX (1)"), std::string::npos) << m;
  EXPECT_THROW(LcmLogSource("/nonexistent/x.lcmlog"), std::runtime_error);
}

// The probe: a corrupted event header segfaulted `orchard-mapper --lcm-log` inside
// liblcm (calloc(INT_MIN)); a truncated tail must be a warning, not a crash.
TEST(LcmLogSource, DamagedLogIsAWarningNamingTheByteAndTheRestIsMapped) {
  const test_support::TestDir test_dir;
  std::vector<std::size_t> offsets;
  const std::string path = write_log(test_dir, "damaged.lcmlog", [&](lcm::LogFile& log) {
    for (int i = 0; i < 5; ++i) {
      offsets.push_back(static_cast<std::size_t>(std::ftell(log.getFilePtr())));
      write_event(log, "LIDAR_POINTS", to_message(small_frame(i)), 100 + i);
    }
  });
  {
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(static_cast<std::streamoff>(offsets[1] + 24));
    const char int_min[4] = {static_cast<char>(0x80), 0, 0, 0};  // data length := INT_MIN
    f.write(int_min, 4);
  }
  fs::resize_file(path, offsets[4] + 50);  // and cut inside the last event
  LcmLogSource src(path);
  std::vector<std::int64_t> ids;
  std::vector<std::string> warnings;
  while (const auto f = src.next()) {
    ids.push_back(f->utime_us);
    for (auto& w : src.take_warnings()) warnings.push_back(w);
  }
  for (auto& w : src.take_warnings()) warnings.push_back(w);
  EXPECT_EQ(ids, (std::vector<std::int64_t>{1000, 1002, 1003}));
  ASSERT_EQ(warnings.size(), 2u);
  EXPECT_NE(warnings[0].find("at byte " + std::to_string(offsets[1]) + ": implausible data length"),
            std::string::npos) << warnings[0];
  EXPECT_NE(warnings[1].find("at byte " + std::to_string(offsets[4]) + ": truncated"),
            std::string::npos) << warnings[1];
  EXPECT_EQ(src.stats().skipped.at("log_damage"), 2);
  EXPECT_DOUBLE_EQ(src.progress(), 1.0);
}

TEST(LcmConvert, MalformedPointCloudIsRejected) {
  orchard::point_cloud_t m = to_message(small_frame(3));
  m.num_points = 5;  // arrays hold 3
  EXPECT_THROW(to_frame(m), std::invalid_argument);
}

}  // namespace
}  // namespace orchard::mapping::io
