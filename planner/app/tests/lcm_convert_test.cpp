// lcm-gen's inline decode() reads its hash through a cast g++ 12 flags as maybe-uninitialized
// once inlined here; the generated header is not ours to change.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include "planner/app/lcm_convert.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace orchard::planner::app {
namespace {

common::Path sample_path() {
  std::vector<common::PathSample> s;
  for (int i = 0; i < 50; ++i) {
    s.push_back({0.1 * i, 0.02 * i * i, 0.3 + 0.01 * i, 0.05 * i - 1.0, 0.8, 0.1 * i,
                 static_cast<common::SegmentKind>(i % 3)});
  }
  return common::Path(s);
}

TEST(LcmConvert, PathRoundTripAndWireValues) {
  const common::Path p = sample_path();
  const orchard::path_t m = to_lcm(p, 42, 1234);
  EXPECT_EQ(m.num_samples, 50);
  EXPECT_EQ(m.frame, "map");
  EXPECT_EQ(m.path_id, 42);
  EXPECT_EQ(m.segment_kind[1], int8_t{orchard::path_t::SEGMENT_HEADLAND_TURN});
  EXPECT_EQ(m.segment_kind[2], int8_t{orchard::path_t::SEGMENT_TRANSIT});
  // Through the wire encoding too.
  std::vector<uint8_t> buf(m.getEncodedSize());
  ASSERT_EQ(m.encode(buf.data(), 0, static_cast<int>(buf.size())), static_cast<int>(buf.size()));
  orchard::path_t d;
  ASSERT_GT(d.decode(buf.data(), 0, static_cast<int>(buf.size())), 0);
  std::string err;
  const auto back = to_core(d, err);
  ASSERT_TRUE(back) << err;
  ASSERT_EQ(back->size(), p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_EQ((*back)[i].x_m, p[i].x_m);
    EXPECT_EQ((*back)[i].curvature_radpm, p[i].curvature_radpm);
    EXPECT_EQ((*back)[i].kind, p[i].kind);
  }
}

TEST(LcmConvert, MalformedPathRejected) {
  orchard::path_t m = to_lcm(sample_path(), 1, 0);
  std::string err;
  m.x_m.pop_back();
  EXPECT_FALSE(to_core(m, err));
  EXPECT_NE(err.find("num_samples"), std::string::npos);
  m = to_lcm(sample_path(), 1, 0);
  m.segment_kind[3] = 9;
  EXPECT_FALSE(to_core(m, err));
  EXPECT_NE(err.find("segment kind"), std::string::npos);
  m = to_lcm(sample_path(), 1, 0);
  m.frame = "odom";
  EXPECT_FALSE(to_core(m, err));
}

TEST(LcmConvert, GridRoundTripAndRejects) {
  common::OccupancyGrid g(7, 5, 0.25, 1.0, -2.0, 0);
  g.at(3, 2) = 100;
  g.at(0, 4) = -1;
  const orchard::grid_map_t m = to_lcm(g, 99);
  std::string err;
  const auto back = to_core(m, err);
  ASSERT_TRUE(back) << err;
  EXPECT_EQ(back->cells, g.cells);
  EXPECT_EQ(back->width, 7);
  EXPECT_DOUBLE_EQ(back->origin_y_m, -2.0);
  orchard::grid_map_t bad = m;
  bad.num_cells = 3;
  EXPECT_FALSE(to_core(bad, err));
  bad = m;
  bad.cells[0] = 101;
  EXPECT_FALSE(to_core(bad, err));
  bad = m;
  bad.resolution_m = 0.0;
  EXPECT_FALSE(to_core(bad, err));
}

}  // namespace
}  // namespace orchard::planner::app
