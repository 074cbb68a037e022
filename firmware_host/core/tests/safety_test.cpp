#include "firmware_host/core/safety.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

namespace orchard::firmware {
namespace {

constexpr int64_t kS = 1'000'000'000;  // ns per s

// NMEA 0183 GGA fix quality, best first: 4 RTK fixed, 5 RTK float, 2/3 differential/PPS, 1
// autonomous. 0 (invalid), 6 (dead reckoning), 7 (manual), 8 (simulator) are never positions.
int reference_rank(int q) {
  const std::vector<std::vector<int>> best_first = {{4}, {5}, {2, 3}, {1}};
  for (std::size_t i = 0; i < best_first.size(); ++i) {
    for (int v : best_first[i]) {
      if (v == q) return static_cast<int>(best_first.size() - i);
    }
  }
  return 0;
}

TEST(Safety, FixQualityFollowsTheGgaOrderForEveryMinimum) {
  for (const bool allow_float : {false, true}) {
    for (const int min : {1, 2, 4, 5}) {
      SafetyConfig c;
      c.min_fix_quality = min;
      c.allow_rtk_float = allow_float;
      for (int q = -1; q <= 9; ++q) {
        const bool expected =
            (reference_rank(q) > 0 && reference_rank(q) >= reference_rank(min)) ||
            (q == 5 && allow_float);
        EXPECT_EQ(fix_quality_ok(q, c), expected) << "q " << q << " min " << min
                                                  << " float " << allow_float;
      }
    }
  }
}

TEST(Safety, DefaultAcceptsOnlyRtkFixed) {
  const SafetyConfig c;
  EXPECT_TRUE(fix_quality_ok(4, c));
  for (int q : {0, 1, 2, 3, 5, 6, 7, 8}) EXPECT_FALSE(fix_quality_ok(q, c)) << q;
}

SafetyInputs healthy(int64_t now_ns) {
  SafetyInputs in;
  in.now_ns = now_ns;
  in.gnss_position_time_ns = now_ns - kS / 10;
  in.gnss_heading_time_ns = now_ns - kS / 10;
  in.gnss_quality = 4;
  in.chassis_time_ns = now_ns - kS / 50;
  return in;
}

TEST(Safety, HealthyInputsGiveNoFault) {
  const SafetyConfig c;
  const SafetyInputs in = healthy(100 * kS);
  EXPECT_EQ(check_localisation(in, c), FaultReason::kNone);
  EXPECT_EQ(check_chassis(in, c, true), FaultReason::kNone);
}

TEST(Safety, StaleIsOlderThanTheTimeout) {
  SafetyConfig c;
  c.gnss_timeout_s = 0.5;
  SafetyInputs in = healthy(100 * kS);
  in.gnss_position_time_ns = in.now_ns - kS / 2 + 1000;  // 1 us within the timeout
  EXPECT_EQ(check_localisation(in, c), FaultReason::kNone);
  in.gnss_position_time_ns -= 2000;  // 1 us beyond
  EXPECT_EQ(check_localisation(in, c), FaultReason::kGnssStale);
  in.gnss_position_time_ns = 0;  // never received
  EXPECT_EQ(check_localisation(in, c), FaultReason::kGnssStale);
}

TEST(Safety, LocalisationChecksInOrderStaleQualityHeading) {
  const SafetyConfig c;
  SafetyInputs in = healthy(100 * kS);
  in.gnss_heading_time_ns = 0;
  EXPECT_EQ(check_localisation(in, c), FaultReason::kHeadingMissing);
  in.gnss_quality = 1;
  EXPECT_EQ(check_localisation(in, c), FaultReason::kFixQuality);
  in.gnss_position_time_ns = in.now_ns - 2 * kS;
  EXPECT_EQ(check_localisation(in, c), FaultReason::kGnssStale);
}

TEST(Safety, HeadingTimeoutIsItsOwn) {
  SafetyConfig c;
  c.gnss_timeout_s = 0.2;
  c.heading_timeout_s = 1.0;
  SafetyInputs in = healthy(100 * kS);
  in.gnss_heading_time_ns = in.now_ns - kS / 2;  // older than the GNSS timeout, within its own
  EXPECT_EQ(check_localisation(in, c), FaultReason::kNone);
  in.gnss_heading_time_ns = in.now_ns - 11 * kS / 10;
  EXPECT_EQ(check_localisation(in, c), FaultReason::kHeadingMissing);
}

TEST(Safety, ChassisChecksInOrderWritesFeedbackException) {
  SafetyConfig c;
  c.max_can_write_failures = 5;
  SafetyInputs in = healthy(100 * kS);
  in.chassis_vehicle_state = 2;
  EXPECT_EQ(check_chassis(in, c, true), FaultReason::kChassisError);
  in.chassis_time_ns = in.now_ns - kS;  // stale beats the reported exception
  EXPECT_EQ(check_chassis(in, c, true), FaultReason::kChassisFeedbackLost);
  in.can_write_failures = 4;
  EXPECT_EQ(check_chassis(in, c, true), FaultReason::kChassisFeedbackLost);
  in.can_write_failures = 5;  // at the limit
  EXPECT_EQ(check_chassis(in, c, true), FaultReason::kCanWriteFailed);
}

TEST(Safety, NeverSeenChassisCountsOnlyWhenFeedbackIsRequired) {
  const SafetyConfig c;
  SafetyInputs in = healthy(100 * kS);
  in.chassis_time_ns = 0;
  EXPECT_EQ(check_chassis(in, c, true), FaultReason::kChassisFeedbackLost);
  EXPECT_EQ(check_chassis(in, c, false), FaultReason::kNone);
  // Once seen, silence is a loss whatever the caller requires.
  in.chassis_time_ns = in.now_ns - kS;
  EXPECT_EQ(check_chassis(in, c, false), FaultReason::kChassisFeedbackLost);
}

TEST(Safety, VehicleStatesOtherThanExceptionAreFine) {
  const SafetyConfig c;
  SafetyInputs in = healthy(100 * kS);
  for (uint8_t s : {0, 1, 3, 255}) {
    in.chassis_vehicle_state = s;
    EXPECT_EQ(check_chassis(in, c, true), FaultReason::kNone) << int(s);
  }
}

TEST(Safety, EveryFaultHasItsOwnText) {
  std::set<std::string> texts;
  for (int r = 1; r <= static_cast<int>(FaultReason::kInvalidPath); ++r) {
    const std::string t = to_string(static_cast<FaultReason>(r));
    EXPECT_FALSE(t.empty()) << r;
    EXPECT_TRUE(texts.insert(t).second) << t;
  }
  EXPECT_STREQ(to_string(FaultReason::kNone), "");
  // The texts are published and matched by the tests in tests/ (e.g. "gnss stale").
  EXPECT_STREQ(to_string(FaultReason::kGnssStale), "gnss stale");
  EXPECT_STREQ(to_string(FaultReason::kChassisFeedbackLost), "chassis feedback lost");
}

}  // namespace
}  // namespace orchard::firmware
