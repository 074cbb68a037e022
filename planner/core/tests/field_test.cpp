#include "planner/core/field.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "planner/core/row_detection.hpp"
#include "planner/core/synthetic_vineyard.hpp"

namespace orchard::planner {
namespace {

TEST(Field, LanesAreMidlinesPlusOuterLanes) {
  // Rows given unordered and in mixed directions.
  const std::vector<Row> rows = {{"b", {{6, 10}, {6, 0}}}, {"a", {{3, 0}, {3, 10}}}, {"c", {{9, 0}, {9, 10}}}};
  FieldConfig c;
  c.lane_extension_m = 1.0;
  const FieldLayout f = make_field_layout(rows, c);
  ASSERT_EQ(f.lanes.size(), 4u);
  EXPECT_DOUBLE_EQ(f.spacing_m, 3.0);
  // The first row given ("b", pointing -y) sets the direction; the normal (left) is +x.
  EXPECT_NEAR(f.direction.y(), -1.0, 1e-12);
  const double xs[] = {1.5, 4.5, 7.5, 10.5};
  for (int i = 0; i < 4; ++i) {
    ASSERT_EQ(f.lanes[i].points_m.size(), 2u);
    EXPECT_NEAR(f.lanes[i].points_m[0].x(), xs[i], 1e-9);
    EXPECT_NEAR(f.lanes[i].points_m[0].y(), 11.0, 1e-9);
    EXPECT_NEAR(f.lanes[i].points_m[1].y(), -1.0, 1e-9);
  }
  EXPECT_EQ(f.rows[0].name, "a");
}

TEST(Field, CurvedRowsGiveCurvedMidlines) {
  const std::vector<Row> rows = {{"a", {{0, 0}, {5, 1}, {10, 0}}}, {"b", {{0, 3}, {5, 4}, {10, 3}}}};
  FieldConfig c;
  c.lane_extension_m = 0.0;
  const FieldLayout f = make_field_layout(rows, c);
  ASSERT_EQ(f.lanes.size(), 3u);
  EXPECT_NEAR(f.lanes[1].points_m[1].x(), 5.0, 1e-9);
  EXPECT_NEAR(f.lanes[1].points_m[1].y(), 2.5, 1e-9);
}

TEST(Field, BadRowsThrow) {
  EXPECT_THROW(make_field_layout({{"a", {{0, 0}, {0, 10}}}}), std::invalid_argument);
  EXPECT_THROW(make_field_layout({{"a", {{0, 0}, {0, 10}}}, {"b", {{0, 0}, {0, 10}}}}), std::invalid_argument);
  EXPECT_THROW(make_field_layout({{"a", {{0, 0}}}, {"b", {{3, 0}, {3, 10}}}}), std::invalid_argument);
}

TEST(RowDetection, FindsSyntheticRowsSpacingAndDirection) {
  SyntheticVineyardSpec s{.width_m = 40.0, .height_m = 50.0, .rows = 12, .first_row_x_m = 3.0};
  s.boxes.push_back({10.0, 20.0, 10.6, 20.6});  // an obstacle between rows: not a row
  s.boxes.push_back({4.0, 2.0, 30.0, 3.0});     // a wall across the headland bridging lanes
  s.boxes.push_back({17.8, 4.0, 18.2, 5.0});    // a bin in line with a row, 3 m off its end
  const auto v = make_synthetic_vineyard(s);
  const RowDetectionResult r = detect_rows(v.grid);
  ASSERT_TRUE(r.ok) << r.reason;
  ASSERT_EQ(r.rows.size(), 12u);
  EXPECT_NEAR(r.spacing_m, 3.0, 0.05);
  EXPECT_LT(r.spacing_stddev_m, 0.05);
  EXPECT_NEAR(std::abs(std::cos(r.direction_rad)), 0.0, 1e-3);
  EXPECT_LT(r.fit_rms_m, 0.2);
  std::vector<Row> rows = r.rows;
  std::sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) { return a.points_m[0].x() < b.points_m[0].x(); });
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const double x = 0.5 * (rows[i].points_m[0].x() + rows[i].points_m[1].x());
    EXPECT_NEAR(x, 3.0 + 3.0 * i, 0.06);
    const double len = (rows[i].points_m[1] - rows[i].points_m[0]).norm();
    EXPECT_NEAR(len, 50.0 - 16.0, 0.5);
  }
}

TEST(RowDetection, RotatedRowsOfPosts) {
  // Rows of posts along a 30 degree direction, drawn cell by cell.
  common::OccupancyGrid g(400, 400, 0.1, 0.0, 0.0, 0);
  const double th = 30.0 * M_PI / 180.0;
  const Eigen::Vector2d d(std::cos(th), std::sin(th)), n(-d.y(), d.x());
  for (int k = 0; k < 6; ++k) {
    for (double a = 0.0; a <= 25.0; a += 1.0) {
      const Eigen::Vector2d p = Eigen::Vector2d(12.0, 5.0) + (k * 2.5 - 6.0) * n + (a - 12.0) * d;
      g.fill_disc_m(p.x(), p.y(), 0.12, 100);
    }
  }
  const RowDetectionResult r = detect_rows(g);
  ASSERT_TRUE(r.ok) << r.reason;
  EXPECT_EQ(r.rows.size(), 6u);
  EXPECT_NEAR(r.spacing_m, 2.5, 0.05);
  EXPECT_NEAR(std::remainder(r.direction_rad - th, M_PI), 0.0, 0.3 * M_PI / 180.0);
}

TEST(RowDetection, EmptyGridGivesReason) {
  const RowDetectionResult r = detect_rows(common::OccupancyGrid(50, 50, 0.1, 0, 0, 0));
  EXPECT_FALSE(r.ok);
  EXPECT_FALSE(r.reason.empty());
}

}  // namespace
}  // namespace orchard::planner
