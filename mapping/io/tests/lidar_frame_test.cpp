#include <gtest/gtest.h>

#include <limits>

#include "mapping/io/lidar_frame.hpp"

namespace orchard::mapping::io {
namespace {

TEST(Sanitize, DropsNonFiniteAndOutOfRangePointsKeepingArraysAligned) {
  LidarFrame f;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  f.points_m = {{1, 0, 0}, {nan, 0, 0}, {0, 0.1f, 0}, {0, inf, 0}, {0, 0, 50}, {3, 4, 0}};
  f.intensity = {1, 2, 3, 4, 5, 6};
  f.ring = {0, 1, 2, 3, 4, 5};
  f.col = {10, 11, 12, 13, 14, 15};
  f.time_offset_s = {0.1f, 0.2f, 0.3f, 0.4f, 0.5f, 0.6f};
  f.rows = 6;
  f.cols = 16;
  const SanitizeReport r = sanitize(f, 0.5, 20.0);
  EXPECT_EQ(r.non_finite, 2u);
  EXPECT_EQ(r.out_of_range, 2u);
  ASSERT_EQ(f.size(), 2u);
  EXPECT_EQ(f.intensity, (std::vector<float>{1, 6}));
  EXPECT_EQ(f.ring, (std::vector<std::int16_t>{0, 5}));
  EXPECT_EQ(f.col, (std::vector<std::int32_t>{10, 15}));
  EXPECT_FLOAT_EQ(f.time_offset_s[1], 0.6f);
  EXPECT_EQ(f.rows, 6);
}

TEST(Sanitize, MismatchedArraysAreDroppedAndTheFrameBecomesUnorganised) {
  LidarFrame f;
  f.points_m = {{1, 0, 0}, {2, 0, 0}};
  f.ring = {0};
  f.col = {0, 1};
  f.rows = 2;
  f.cols = 2;
  const SanitizeReport r = sanitize(f, 0.0, 100.0);
  EXPECT_EQ(r.bad_arrays, 1u);
  EXPECT_TRUE(f.ring.empty());
  EXPECT_EQ(f.rows, 0);
  EXPECT_EQ(f.size(), 2u);
}

TEST(Sanitize, EmptyFrameStaysEmpty) {
  LidarFrame f;
  const SanitizeReport r = sanitize(f, 0.5, 100.0);
  EXPECT_EQ(r.non_finite + r.out_of_range + r.bad_arrays, 0u);
  EXPECT_TRUE(f.empty());
}

}  // namespace
}  // namespace orchard::mapping::io
