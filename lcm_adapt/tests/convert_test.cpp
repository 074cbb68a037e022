#include "lcm_adapt/convert.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

namespace orchard::lcm_adapt {
namespace {

common::Path arc_path() {
  std::vector<Eigen::Vector2d> pts;
  for (int i = 0; i < 40; ++i) pts.emplace_back(3.0 * std::cos(0.02 * i), 3.0 * std::sin(0.02 * i));
  common::Path p = common::Path::from_points(pts, 0.8, common::SegmentKind::kHeadlandTurn);
  p.mutable_samples()[5].kind = common::SegmentKind::kTransit;
  return p;
}

TEST(ConvertPath, RoundTripKeepsEverySample) {
  const common::Path p = arc_path();
  const orchard::path_t m = to_message(p, 11, 99);
  EXPECT_EQ(m.frame, "map");
  EXPECT_EQ(m.num_samples, 40);
  const auto back = to_core(m, Limits{});
  ASSERT_TRUE(back) << back.error;
  ASSERT_EQ(back.value->size(), p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_EQ((*back.value)[i].x_m, p[i].x_m);
    EXPECT_EQ((*back.value)[i].curvature_radpm, p[i].curvature_radpm);
    EXPECT_EQ((*back.value)[i].kind, p[i].kind);
  }
}

TEST(ConvertPath, InconsistentArraysAndLimit) {
  orchard::path_t m = to_message(arc_path(), 1, 0);
  m.num_samples = 39;
  EXPECT_FALSE(to_core(m, Limits{}));
  m = to_message(arc_path(), 1, 0);
  Limits tight;
  tight.max_path_samples = 10;
  const auto d = to_core(m, tight);
  ASSERT_FALSE(d);
  EXPECT_NE(d.error.find("limit 10"), std::string::npos) << d.error;
  m.frame = "";  // older senders left the frame empty: read as "map"
  EXPECT_TRUE(to_core(m, Limits{}));
}

TEST(ConvertGrid, RoundTripAndValueRange) {
  common::OccupancyGrid g(7, 3, 0.05, 1.5, -2.0, -1);
  g.at(6, 2) = 100;
  const auto back = to_core(to_message(g, 1), Limits{});
  ASSERT_TRUE(back) << back.error;
  EXPECT_EQ(back.value->width, 7);
  EXPECT_EQ(back.value->origin_x_m, 1.5);
  EXPECT_EQ(back.value->cells, g.cells);
  orchard::grid_map_t bad = to_message(g, 1);
  bad.cells[0] = 101;
  EXPECT_NE(to_core(bad, Limits{}).error.find("outside -1..100"), std::string::npos);
}

}  // namespace
}  // namespace orchard::lcm_adapt

namespace orchard::lcm_adapt {
namespace {

const common::Datum kSite{37.07420, 117.91777, 10.0};

TEST(ConvertDatum, StatedRoundTripsAndZeroIsNotStated) {
  const orchard::datum_t m = to_message(std::optional<common::Datum>(kSite));
  EXPECT_EQ(m.latitude_deg, kSite.latitude_deg);
  EXPECT_EQ(m.height_m, kSite.height_m);
  ASSERT_TRUE(to_core(m).has_value());
  EXPECT_EQ(to_core(m)->longitude_deg, kSite.longitude_deg);
  const orchard::datum_t zero = to_message(std::nullopt);
  EXPECT_EQ(zero.latitude_deg, 0.0);
  EXPECT_FALSE(to_core(zero).has_value());
  EXPECT_TRUE(unstated_datum_warning(zero, "PATH").has_value());
  EXPECT_FALSE(unstated_datum_warning(m, "PATH").has_value());
}

TEST(ConvertDatum, PathWithAForeignDatumIsRefusedOursAndUnstatedAccepted) {
  Limits controller;
  controller.own_datum = kSite;
  const common::Path p = arc_path();
  EXPECT_TRUE(to_core(to_message(p, 3, 0, kSite), controller));
  EXPECT_TRUE(to_core(to_message(p, 3, 0, std::nullopt), controller));  // older sender
  // 0.0001 deg of latitude, about 11.1 m: refused, the distance named as GeographicLib gives it.
  common::Datum north = kSite;
  north.latitude_deg += 1e-4;
  const auto refused = to_core(to_message(p, 3, 0, north), controller);
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error.find("is not ours"), std::string::npos) << refused.error;
  const double d_m = common::LocalEnu(kSite).to_enu({north.latitude_deg, north.longitude_deg,
                                                      north.height_m}).norm();
  EXPECT_NEAR(d_m, 11.1, 0.05);
  char expect[32];
  std::snprintf(expect, sizeof(expect), "%.3f m from ours", d_m);
  EXPECT_NE(refused.error.find(expect), std::string::npos) << refused.error;
  // 2 cm of height lies within the 5 cm tolerance; 10 cm does not.
  common::Datum up = kSite;
  up.height_m += 0.02;
  EXPECT_TRUE(to_core(to_message(p, 3, 0, up), controller));
  up.height_m += 0.08;
  EXPECT_FALSE(to_core(to_message(p, 3, 0, up), controller));
  // No own datum (a display tool): anything goes.
  EXPECT_TRUE(to_core(to_message(p, 3, 0, north), Limits{}));
}

TEST(ConvertDatum, GridCarriesItsDatum) {
  common::OccupancyGrid g(4, 3, 0.5, -1.0, 2.0, 0);
  g.datum = kSite;
  const auto back = to_core(to_message(g, 5), Limits{});
  ASSERT_TRUE(back) << back.error;
  ASSERT_TRUE(back.value->datum.has_value());
  EXPECT_EQ(back.value->datum->latitude_deg, kSite.latitude_deg);
  g.datum.reset();
  EXPECT_FALSE(to_core(to_message(g, 5), Limits{}).value->datum.has_value());
}

// Every field of the loop summary lands in its own CONTROLLER_STATUS field and comes back:
// distinct values catch a swapped pair.
TEST(ConvertLoopStats, EveryFieldToItsOwnAndBack) {
  const firmware::LoopStatsSummary s{1001, 3, 50.5, 11.0, 12.0, 13.0, 21.0, 22.0, 23.0};
  // rate, jitter p50/p99/max, compute p50/p99/max of the summary or of the message.
  const auto timing = [](const auto& x) {
    return std::vector<double>{x.rate_hz,        x.jitter_p50_us,  x.jitter_p99_us, x.jitter_max_us,
                               x.compute_p50_us, x.compute_p99_us, x.compute_max_us};
  };
  const std::vector<double> expected{50.5, 11.0, 12.0, 13.0, 21.0, 22.0, 23.0};
  orchard::controller_status_t m{};
  set_loop_stats(m, s);
  EXPECT_EQ(m.cycles, 1001);
  EXPECT_EQ(m.overruns, 3);
  EXPECT_EQ(timing(m), expected);
  const firmware::LoopStatsSummary back = loop_stats_of(m);
  EXPECT_EQ(back.cycles, 1001);
  EXPECT_EQ(back.overruns, 3);
  EXPECT_EQ(timing(back), expected);
}

}  // namespace
}  // namespace orchard::lcm_adapt
