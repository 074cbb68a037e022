#include "lcm_adapt/convert.hpp"

#include <gtest/gtest.h>

#include <cmath>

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
