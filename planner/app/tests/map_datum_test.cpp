#include "planner/app/map_datum.hpp"

#include <GeographicLib/LocalCartesian.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <utility>

namespace orchard::planner::app {
namespace {

const common::Datum kSite{37.07420, 117.91777, 0.0};

common::OccupancyGrid field_grid(std::optional<common::Datum> datum) {
  common::OccupancyGrid g(600, 400, 0.1, -5.0, -3.0, 0);  // 60 m x 40 m
  g.fill_rect_m(10.0, 5.0, 11.0, 30.0, 100);
  g.datum = datum;
  return g;
}

TEST(MapDatum, NotStatedIsTakenAsTheSiteDatumWithAWarning) {
  const MapDatumResult r = reconcile_map_datum(field_grid(std::nullopt), kSite, {}, "grid.yaml");
  ASSERT_TRUE(r.grid);
  EXPECT_TRUE(r.warning);
  EXPECT_NE(r.message.find("grid.yaml: datum not stated"), std::string::npos) << r.message;
  ASSERT_TRUE(r.grid->datum);
  EXPECT_EQ(r.grid->datum->latitude_deg, kSite.latitude_deg);
  EXPECT_EQ(r.grid->origin_x_m, -5.0);
}

TEST(MapDatum, OursWithinToleranceIsUsedAsItIs) {
  common::Datum close = kSite;
  close.height_m += 0.01;
  const MapDatumResult r = reconcile_map_datum(field_grid(close), kSite, {}, "GRID_MAP");
  ASSERT_TRUE(r.grid);
  EXPECT_FALSE(r.converted);
  EXPECT_TRUE(r.message.empty()) << r.message;
}

TEST(MapDatum, ForeignIsRefusedWhenConversionIsOff) {
  common::Datum other = kSite;
  other.latitude_deg += 2e-4;  // about 22 m north
  MapDatumConfig cfg;
  cfg.convert = false;
  const MapDatumResult r = reconcile_map_datum(field_grid(other), kSite, cfg, "grid.yaml");
  EXPECT_FALSE(r.grid);
  EXPECT_NE(r.message.find("refused (map_datum.convert: false)"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("22.1"), std::string::npos) << r.message;
}

// Independent: every checked cell centre, taken from the foreign frame to geodetic
// (GeographicLib Reverse) and into the site frame (Forward), lands where the converted grid
// says it is, to a few millimetres.
TEST(MapDatum, ConvertedGridPutsCellsWhereGeographicLibDoes) {
  const common::Datum other{37.07455, 117.91740, 3.0};  // about 39 m north, 33 m west, 3 m up
  const common::OccupancyGrid before = field_grid(other);
  const MapDatumResult r = reconcile_map_datum(before, kSite, {}, "grid.yaml");
  ASSERT_TRUE(r.grid) << r.message;
  EXPECT_TRUE(r.converted);
  EXPECT_NE(r.message.find("converted: origin shifted by"), std::string::npos) << r.message;
  EXPECT_EQ(r.grid->datum->longitude_deg, kSite.longitude_deg);
  const GeographicLib::LocalCartesian from(other.latitude_deg, other.longitude_deg, other.height_m);
  const GeographicLib::LocalCartesian site(kSite.latitude_deg, kSite.longitude_deg, kSite.height_m);
  const std::pair<int, int> corners_and_inside[] = {{0, 0}, {599, 0}, {0, 399}, {599, 399}, {150, 250}};
  for (const auto& [cx, cy] : corners_and_inside) {
    const Eigen::Vector2d p = before.cell_center(cx, cy);
    double lat = 0, lon = 0, h = 0, x = 0, y = 0, z = 0;
    from.Reverse(p.x(), p.y(), 0.0, lat, lon, h);
    site.Forward(lat, lon, h, x, y, z);
    const Eigen::Vector2d q = r.grid->cell_center(cx, cy);
    EXPECT_NEAR(q.x(), x, 5e-3) << cx << "," << cy;
    EXPECT_NEAR(q.y(), y, 5e-3) << cx << "," << cy;
  }
  EXPECT_NEAR(r.shift_y_m, 38.8, 0.2);
  EXPECT_NEAR(r.shift_x_m, -32.9, 0.2);
  EXPECT_EQ(r.grid->cells, before.cells);
}

TEST(MapDatum, ARotationTheGridCannotCarryIsRefused) {
  // 0.2 deg of longitude (about 18 km): meridian convergence 2.1e-3 rad, 15 cm over the
  // 72 m diagonal, more than a quarter of a 10 cm cell.
  common::Datum far = kSite;
  far.longitude_deg += 0.2;
  const MapDatumResult r = reconcile_map_datum(field_grid(far), kSite, {}, "grid.yaml");
  EXPECT_FALSE(r.grid);
  EXPECT_NE(r.message.find("rotation"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("remap in the site datum"), std::string::npos) << r.message;
}

}  // namespace
}  // namespace orchard::planner::app
