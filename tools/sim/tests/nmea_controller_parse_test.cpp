// The simulator's NMEA as the controller's own parser and fix builder read it: the interface
// contract between tools/sim and firmware_host/drivers.
#include <gtest/gtest.h>

#include <cmath>

#include "common/angles.hpp"
#include "firmware_host/drivers/gnss_fix.hpp"
#include "firmware_host/drivers/nmea_parser.hpp"
#include "tools/sim/nmea_writer.hpp"
#include "tools/sim/rtk_receiver.hpp"

using namespace orchard::sim;
namespace fw = orchard::firmware;

namespace {

RtkReceiverConfig noiseless() {
  RtkReceiverConfig c;
  c.fixed = RtkNoiseConfig{0.0, 0.0, 0.0, 1.0, 0.0};
  c.floating = c.fixed;
  c.speed_sigma_mps = 0.0;
  return c;
}

}  // namespace

TEST(NmeaContract, ControllerDecodesPositionHeadingSpeedAndQuality) {
  const orchard::common::Datum datum{};
  RtkReceiver rx(noiseless(), datum);
  RtkTruth truth;
  truth.pose = {123.456, -78.9, 2.0};
  truth.v_mps = 1.0;
  const NmeaOptions opts{"GN", -9.5, 3};
  fw::NmeaStreamParser parser;
  fw::GnssFixBuilder builder(datum);
  for (FixMode mode : {FixMode::kFixed, FixMode::kFloat}) {
    const RtkEpoch e = rx.sample(1.0, truth, mode);
    for (const std::string& s : nmea_sentences(e, 1'765'540'800'000'000, opts)) {
      parser.feed(s, [&](const fw::NmeaSentence& ns) { builder.apply(ns, 1); });
    }
    const fw::GnssFix& f = builder.fix();
    ASSERT_TRUE(f.position_valid);
    EXPECT_EQ(f.quality, mode == FixMode::kFixed ? 4 : 5);
    // 7 decimals of a minute: better than 0.2 mm.
    EXPECT_NEAR(f.east_m, e.enu_m.x(), 5e-4);
    EXPECT_NEAR(f.north_m, e.enu_m.y(), 5e-4);
    EXPECT_NEAR(f.up_m, e.enu_m.z(), 2e-3);
    ASSERT_TRUE(f.heading_valid);
    EXPECT_NEAR(orchard::common::heading_deg_to_enu_yaw(f.heading_true_deg), 2.0, 1e-4);
    ASSERT_TRUE(f.velocity_valid);
    EXPECT_NEAR(f.speed_mps, 1.0, 1e-3);
    EXPECT_TRUE(f.gst_valid);
  }
  EXPECT_EQ(parser.counters().total_bad(), 0);
}

TEST(NmeaContract, GarbageIsCountedNeverAccepted) {
  std::mt19937_64 rng(11);
  fw::NmeaStreamParser parser;
  int accepted = 0;
  for (int i = 0; i < 300; ++i) parser.feed(garbage_burst(rng), [&](const auto&) { ++accepted; });
  EXPECT_EQ(accepted, 0);
  EXPECT_GT(parser.counters().total_bad() + parser.counters().garbage_bytes, 0);
}

TEST(NmeaContract, NoFixIsReadAsInvalid) {
  RtkReceiver rx(noiseless(), orchard::common::Datum{});
  fw::NmeaStreamParser parser;
  fw::GnssFixBuilder builder;
  for (const std::string& s : nmea_sentences(rx.sample(0.0, RtkTruth{}, FixMode::kNone), 0)) {
    parser.feed(s, [&](const fw::NmeaSentence& ns) { builder.apply(ns, 1); });
  }
  EXPECT_EQ(parser.counters().total_bad(), 0);
  EXPECT_FALSE(builder.fix().position_valid && builder.fix().quality != 0);
}
