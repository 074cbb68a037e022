#include "tools/eval/table2_report.hpp"

#include <gtest/gtest.h>

using namespace orchard::eval;
using orchard::common::SegmentKind;

namespace {
TrackingStats stats(double row_mean, double row_max, double turn_mean, double turn_max) {
  TrackingStats s;
  s.ok = true;
  s.row = {100, row_mean, row_max, 0, 0, 0, 10, 10};
  s.turn = {20, turn_mean, turn_max, 0, 0, 0, 5, 5};
  s.overall = {120, (row_mean * 100 + turn_mean * 20) / 120, std::max(row_max, turn_max), 0, 0, 0, 15, 15};
  return s;
}
}  // namespace

TEST(Table2Report, PaperNumbersAndTargets) {
  EXPECT_DOUBLE_EQ(paper_value(PathStyle::kSmooth, SegmentKind::kHeadlandTurn, false).max_m, 0.1768);
  EXPECT_DOUBLE_EQ(paper_value(PathStyle::kComb, SegmentKind::kRow, false).mean_m, 0.0162);
  EXPECT_DOUBLE_EQ(paper_value(PathStyle::kComb, SegmentKind::kRow, true).max_m, 1.0);
  EXPECT_TRUE(meets_targets(stats(0.009, 0.039, 0.049, 0.099)));
  EXPECT_FALSE(meets_targets(stats(0.011, 0.039, 0.049, 0.099)));
  EXPECT_FALSE(meets_targets(stats(0.009, 0.039, 0.049, 0.101)));
}

TEST(Table2Report, PrintsMeasuredBesidePaperAndTarget) {
  const std::string t = format_table2({{"smooth run", PathStyle::kSmooth, stats(0.005, 0.02, 0.08, 0.2)},
                                       {"comb run", PathStyle::kComb, stats(0.01, 0.03, 0.3, 0.9)}});
  EXPECT_NE(t.find("smooth run"), std::string::npos);
  EXPECT_NE(t.find("0.1081"), std::string::npos);  // paper, smooth U-turn mean
  EXPECT_NE(t.find("0.2580"), std::string::npos);  // paper, comb U-turn mean
  EXPECT_NE(t.find("0.0800"), std::string::npos);  // measured
  EXPECT_NE(t.find("MISS"), std::string::npos);    // 0.08 > 0.05 target
  EXPECT_NE(t.find("met"), std::string::npos);
}
