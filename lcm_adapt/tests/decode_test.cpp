// Hostile packets against the wire walker and decode: every one comes back as an error that
// names the field, never as an exception, an abort or an allocation the packet cannot back.
#include "lcm_adapt/decode.hpp"
#include "lcm_adapt/decode_as.hpp"

#include <gtest/gtest.h>

#include <climits>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "lcm_adapt/convert.hpp"
#include "wire_bytes.hpp"

namespace orchard::lcm_adapt {
namespace {

using test::encode;
using test::put_be_int32;

// path_t layout: fingerprint 0..7, utime 8..15, path_id 16..23, frame length at 24, "map\0"
// at 28..31, num_samples at 32.
constexpr std::size_t kFrameLenAt = 24;
constexpr std::size_t kNumSamplesAt = 32 + 65;  // after frame "map", datum_t and signature_t

/// m's bytes (lcm-gen encode) decoded again by lcm_adapt's decode of its type (decode_as is the
/// type's own decode_*: DecodeAs.ChoosesTheTypesOwnDecode).
template <class Msg>
Decoded<Msg> decode_encoded(const Msg& m) {
  const auto b = encode(m);
  return decode_as<Msg>(b.data(), b.size(), Limits{});
}

orchard::path_t straight(int n) {
  std::vector<Eigen::Vector2d> pts;
  for (int i = 0; i < n; ++i) pts.emplace_back(0.05 * i, 0.0);
  return to_message(common::Path::from_points(pts, 1.0), 7, 123);
}

TEST(DecodePath, ValidPacketDecodes) {
  const auto b = encode(straight(50));
  const auto d = decode_path(b.data(), b.size(), Limits{});
  ASSERT_TRUE(d) << d.error;
  EXPECT_EQ(d.value->size(), 50u);
  EXPECT_NEAR(d.value->length_m(), 49 * 0.05, 1e-9);
}

// The frame string's length word made hostile: length 0 is an error naming the string (not a
// length error), a string longer than the packet one that says it overruns.
TEST(DecodePath, HostileFrameLengthIsRefusedWithItsReason) {
  const struct {
    int32_t length;
    std::vector<std::string> reasons;
  } cases[] = {{0, {"frame", "string length 0"}}, {4000, {"overruns"}}};
  for (const auto& c : cases) {
    auto b = encode(straight(5));
    put_be_int32(b, kFrameLenAt, c.length);
    const auto d = decode_path(b.data(), b.size(), Limits{});
    ASSERT_FALSE(d) << "frame length " << c.length;
    for (const std::string& why : c.reasons) {
      EXPECT_NE(d.error.find(why), std::string::npos) << d.error;
    }
  }
}

class HostileCount : public ::testing::TestWithParam<int32_t> {};

// The probe: num_samples -1, INT_MAX, 10^8 in a 52-byte packet.
TEST_P(HostileCount, RefusedBeforeAllocation) {
  auto b = encode(straight(5));
  b.resize(52 + 65);  // 65: datum_t and signature_t after the frame
  put_be_int32(b, kNumSamplesAt, GetParam());
  const auto d = decode_path(b.data(), b.size(), Limits{});
  ASSERT_FALSE(d);
  EXPECT_NE(d.error.find("num_samples"), std::string::npos) << d.error;
  // With the sample limit lifted, the packet size alone still refuses it (no 800 MB resize).
  Limits open;
  open.max_path_samples = INT_MAX;
  const auto d2 = decode_path(b.data(), b.size(), open);
  ASSERT_FALSE(d2);
  EXPECT_NE(d2.error.find("byte"), std::string::npos) << d2.error;
}
INSTANTIATE_TEST_SUITE_P(Probe, HostileCount,
                         ::testing::Values(-1, INT_MAX, 100'000'000, INT_MIN, 1'000'001));

/// Why decode_path refuses the bytes of `m` ("(accepted)" when it does not).
std::string path_refusal(const orchard::path_t& m) {
  const auto b = encode(m);
  const auto d = decode_path(b.data(), b.size(), Limits{});
  return d ? std::string("(accepted)") : d.error;
}

TEST(DecodePath, NanSampleIsRefused) {
  auto m = straight(10);
  m.y_m[3] = std::nan("");
  const std::string why = path_refusal(m);
  EXPECT_NE(why.find("sample 3 is not finite"), std::string::npos) << why;
}

TEST(DecodePath, NonMonotonicArcLengthIsRefused) {
  auto m = straight(10);
  m.s_m[6] = m.s_m[4];
  const std::string why = path_refusal(m);
  EXPECT_NE(why.find("arc length decreases at sample 6"), std::string::npos) << why;
}

TEST(DecodePath, WrongFrameAndKindAreRefused) {
  auto m = straight(4);
  m.frame = "odom";
  EXPECT_NE(path_refusal(m).find("odom"), std::string::npos);
  m = straight(4);
  m.segment_kind[2] = 9;
  EXPECT_NE(path_refusal(m).find("segment kind"), std::string::npos);
  EXPECT_EQ(path_refusal(straight(4)), "(accepted)");
}

TEST(DecodePath, OtherTypeAndTruncationAreRefused) {
  orchard::control_request_t r{};
  const auto rb = encode(r);
  EXPECT_NE(decode_path(rb.data(), rb.size(), Limits{}).error.find("fingerprint"), std::string::npos);
  auto b = encode(straight(20));
  for (std::size_t cut : {0ul, 7ul, 30ul, b.size() - 1}) {
    EXPECT_FALSE(decode_path(b.data(), cut, Limits{})) << cut;
  }
  EXPECT_FALSE(decode_path(nullptr, 100, Limits{}));
}

// Property: no truncation or byte corruption of a valid packet throws; each decodes or fails.
TEST(DecodeProperty, CorruptedPacketsNeverThrow) {
  std::mt19937 rng(15);
  const auto good = encode(straight(30));
  int refused = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    auto b = good;
    std::uniform_int_distribution<std::size_t> at(0, b.size() - 1);
    const int flips = 1 + trial % 4;
    for (int k = 0; k < flips; ++k) b[at(rng)] = static_cast<unsigned char>(rng());
    b.resize(std::uniform_int_distribution<std::size_t>(0, b.size())(rng));
    EXPECT_NO_THROW({
      const auto d = decode_path(b.data(), b.size(), Limits{});
      if (!d) ++refused;
      EXPECT_EQ(d.ok(), d.error.empty());
    });
  }
  EXPECT_GT(refused, 2000);
}

TEST(DecodeGrid, HostileCellsAndRoundTrip) {
  common::OccupancyGrid g(20, 10, 0.1, -1.0, 2.0, 0);
  g.at(3, 4) = 100;
  auto b = encode(to_message(g, 5));
  const auto d = decode_grid_map(b.data(), b.size(), Limits{});
  ASSERT_TRUE(d) << d.error;
  EXPECT_EQ(d.value->cells, g.cells);
  // num_cells sits after fingerprint, utime, frame "map", datum, sig, resolution, origin,
  // width, height.
  const std::size_t at = 8 + 8 + 4 + 4 + 65 + 24 + 8;  // (65: datum_t and signature_t)
  for (int32_t n : {-1, INT_MAX, 100'000'000}) {
    auto h = b;
    put_be_int32(h, at, n);
    const auto r = decode_grid_map(h.data(), h.size(), Limits{});
    ASSERT_FALSE(r);
    EXPECT_NE(r.error.find("num_cells"), std::string::npos) << r.error;
  }
  const auto refused = [](const orchard::grid_map_t& m) {
    const auto bytes = encode(m);
    return !decode_grid_map(bytes.data(), bytes.size(), Limits{});
  };
  auto w = to_message(g, 5);
  w.width = 21;  // disagrees with num_cells
  EXPECT_TRUE(refused(w));
  w = to_message(g, 5);
  w.resolution_m = std::nan("");
  EXPECT_TRUE(refused(w));
}

TEST(DecodeCloud, HostileCount) {
  orchard::point_cloud_t m{};
  m.sensor = "os1";
  m.num_points = 2;
  m.x = m.y = m.z = m.intensity = m.time_offset_s = {1.f, 2.f};
  m.ring = {0, 1};
  auto b = encode(m);
  ASSERT_TRUE(decode_point_cloud(b.data(), b.size(), Limits{}));
  const std::size_t at = 8 + 16 + 4 + 4 + 8;  // num_points
  put_be_int32(b, at, INT_MAX);
  const auto d = decode_point_cloud(b.data(), b.size(), Limits{});
  ASSERT_FALSE(d);
  EXPECT_NE(d.error.find("num_points"), std::string::npos);
  put_be_int32(b, 8 + 16, 0);  // sensor string length 0
  EXPECT_NE(decode_point_cloud(b.data(), b.size(), Limits{}).error.find("sensor"), std::string::npos);
}

TEST(DecodeRequests, CommandsModesAndFiniteness) {
  orchard::control_request_t r{};
  r.command = orchard::control_request_t::CMD_START;
  EXPECT_TRUE(decode_encoded(r));
  r.command = 42;
  EXPECT_NE(decode_encoded(r).error.find("unknown command"), std::string::npos);
  orchard::plan_request_t p{};
  p.mode = orchard::plan_request_t::MODE_COVERAGE;
  EXPECT_TRUE(decode_encoded(p));
  p.start_x_m = INFINITY;
  EXPECT_FALSE(decode_encoded(p));
  p.start_x_m = 0;
  p.mode = 9;
  EXPECT_FALSE(decode_encoded(p));
  orchard::gnss_fix_t f{};
  f.east_m = std::nan("");
  EXPECT_FALSE(decode_encoded(f));
}

// The status walkers know the layouts: a real message passes, each string made hostile fails.
TEST(DecodeStatus, WalkersMatchTheLayouts) {
  orchard::controller_status_t c{};
  c.fault_text = "gnss stale";
  c.request_refused = "path 3 incomplete";
  c.num_reject_channels = 2;
  c.reject_channel = {"PATH", "CONTROL_REQUEST"};
  c.reject_count = {3, 1};
  c.last_reject = "PATH: x";
  auto b = encode(c);
  const auto d = decode_controller_status(b.data(), b.size(), Limits{});
  ASSERT_TRUE(d) << d.error;
  EXPECT_EQ(d.value->reject_count[0], 3);
  put_be_int32(b, 8 + 9, 0);  // fault_text length 0
  EXPECT_NE(decode_controller_status(b.data(), b.size(), Limits{}).error.find("fault_text"),
            std::string::npos);

  orchard::planner_status_t p{};
  p.message = "ok";
  p.last_reject = "";
  const auto dp = decode_encoded(p);
  ASSERT_TRUE(dp) << dp.error;
  b = encode(p);
  b.resize(b.size() - 1);
  EXPECT_FALSE(decode_planner_status(b.data(), b.size(), Limits{}));

  orchard::mapper_status_t m{};
  m.message = "mapping";
  m.num_reject_channels = 1;
  m.reject_channel = {"LIDAR_POINTS"};
  m.reject_count = {4};
  const auto dm = decode_encoded(m);
  ASSERT_TRUE(dm) << dm.error;
  b = encode(m);
  put_be_int32(b, b.size() - 1 - 4 - 8 - 17 - 4, INT_MAX);  // num_reject_channels
  EXPECT_FALSE(decode_mapper_status(b.data(), b.size(), Limits{}));
}

// The fixed-layout messages the replay, the simulator and the controller's sim clock read:
// a valid packet round-trips, another type or a cut packet is an error, never an exception.
TEST(DecodeFixed, DriveChassisAndSimClockRoundTripAndRefuseDamage) {
  orchard::drive_cmd_t d{};
  d.utime = 11;
  d.cycle = 4;
  d.v_mps = 0.5;
  d.reason = 2;
  auto b = encode(d);
  const auto dd = decode_drive_cmd(b.data(), b.size(), Limits{});
  ASSERT_TRUE(dd) << dd.error;
  EXPECT_EQ(dd.value->cycle, 4);
  EXPECT_EQ(dd.value->v_mps, 0.5);
  EXPECT_FALSE(decode_drive_cmd(b.data(), b.size() - 1, Limits{}));
  EXPECT_NE(decode_chassis_state(b.data(), b.size(), Limits{}).error.find("fingerprint"),
            std::string::npos);

  orchard::chassis_state_t c{};
  c.odom_left_m = 3.25;
  const auto dc = decode_encoded(c);
  ASSERT_TRUE(dc) << dc.error;
  EXPECT_EQ(dc.value->odom_left_m, 3.25);

  orchard::sim_clock_t t{};
  t.tick = 9;
  t.period_s = 0.02;
  b = encode(t);
  const auto dt = decode_sim_clock(b.data(), b.size(), Limits{});
  ASSERT_TRUE(dt) << dt.error;
  EXPECT_EQ(dt.value->tick, 9);
  EXPECT_FALSE(decode_sim_clock(b.data(), 10, Limits{}));

  orchard::sim_clock_ack_t a{};
  a.tick = 9;
  a.client = "orchard-controller";
  a.can_frames = 120;
  b = encode(a);
  const auto da = decode_sim_clock_ack(b.data(), b.size(), Limits{});
  ASSERT_TRUE(da) << da.error;
  EXPECT_EQ(da.value->client, "orchard-controller");
  EXPECT_EQ(da.value->can_frames, 120);
  put_be_int32(b, 8 + 16, INT_MAX);  // the client string's length
  const auto bad = decode_sim_clock_ack(b.data(), b.size(), Limits{});
  EXPECT_FALSE(bad);
  EXPECT_NE(bad.error.find("client"), std::string::npos) << bad.error;
}

// decode_as<Msg> is the type's own decode_*: the same value for good bytes, the same refusal
// (the type's extra checks included) for bad ones.
TEST(DecodeAs, ChoosesTheTypesOwnDecode) {
  const auto b = encode(straight(20));
  const auto by_type = decode_as<orchard::path_t>(b.data(), b.size(), Limits{});
  ASSERT_TRUE(by_type) << by_type.error;
  EXPECT_EQ(by_type.value->num_samples, 20);
  EXPECT_EQ(decode_as<orchard::path_t>(b.data(), 30, Limits{}).error,
            decode_path_msg(b.data(), 30, Limits{}).error);
  // path_t bytes are not a tracking_t: the fingerprint says so.
  EXPECT_NE(decode_as<orchard::tracking_t>(b.data(), b.size(), Limits{}).error.find("fingerprint"),
            std::string::npos);

  orchard::gnss_fix_t f{};
  f.north_m = std::nan("");
  const auto fb = encode(f);
  const auto g = decode_as<orchard::gnss_fix_t>(fb.data(), fb.size(), Limits{});
  EXPECT_FALSE(g);
  EXPECT_EQ(g.error, decode_gnss_fix(fb.data(), fb.size(), Limits{}).error);

  orchard::control_request_t r{};
  r.command = 99;
  const auto rb = encode(r);
  EXPECT_EQ(decode_as<orchard::control_request_t>(rb.data(), rb.size(), Limits{}).error,
            decode_control_request(rb.data(), rb.size(), Limits{}).error);
  EXPECT_FALSE(decode_as<orchard::control_request_t>(rb.data(), rb.size(), Limits{}));
}

}  // namespace
}  // namespace orchard::lcm_adapt
