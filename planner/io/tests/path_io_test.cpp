#include "planner/io/path_io.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "common/image.hpp"
#include "planner/core/planner.hpp"
#include "planner/core/synthetic_vineyard.hpp"
#include "tests/support/test_dir.hpp"

namespace orchard::planner::io {
namespace {

namespace fs = std::filesystem;

class PathIo : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto v = make_paper_30x30_vineyard();
    grid_ = v.grid;
    rows_ = v.rows;
    Planner planner(v.grid, PlannerConfig{});
    const PlanResult r = planner.plan_coverage(make_field_layout(v.rows), {.start = {1.5, 1.5, 0.0}});
    ASSERT_TRUE(r.ok) << r.reason;
    path_ = r.path;
  }
  const test_support::TestDir test_dir_;  ///< this test's own folder (tests run in parallel)
  const fs::path dir_ = test_dir_.path();
  common::OccupancyGrid grid_;
  std::vector<Row> rows_;
  common::Path path_;
};

TEST_F(PathIo, GeoJsonThroughDatum) {
  const std::string f = (dir_ / "path.geojson").string();
  const common::Datum datum;
  write_path_geojson(f, path_, datum);
  std::ifstream in(f);
  const auto doc = nlohmann::json::parse(in);
  EXPECT_EQ(doc["type"], "FeatureCollection");
  ASSERT_EQ(doc["features"].size(), path_.segments().size());
  const auto& first = doc["features"][0];
  EXPECT_EQ(first["properties"]["segment"], common::to_string(path_[0].kind));
  const double lon = first["geometry"]["coordinates"][0][0], lat = first["geometry"]["coordinates"][0][1];
  // Independent: a local flat-earth approximation at the datum agrees to millimetres over 30 m.
  const double r_earth = 6378137.0;
  const double lat0 = datum.latitude_deg * M_PI / 180.0;
  const double e2 = 6.69437999014e-3;
  const double rn = r_earth / std::sqrt(1 - e2 * std::sin(lat0) * std::sin(lat0));
  const double rm = rn * (1 - e2) / (1 - e2 * std::sin(lat0) * std::sin(lat0));
  EXPECT_NEAR((lon - datum.longitude_deg) * M_PI / 180.0 * rn * std::cos(lat0), path_[0].x_m, 5e-3);
  EXPECT_NEAR((lat - datum.latitude_deg) * M_PI / 180.0 * rm, path_[0].y_m, 5e-3);
}

TEST_F(PathIo, PngShowsMapAndColouredPath) {
  const std::string f = (dir_ / "plan.png").string();
  write_plan_png(f, grid_, path_, rows_, {.title = "test"});
  const common::RgbImage img = common::read_png(f);
  EXPECT_GE(img.width(), 600);
  int green = 0, orange = 0, black = 0;
  for (int r = 0; r < img.height(); ++r) {
    for (int c = 0; c < img.width(); ++c) {
      const auto p = img.get(c, r);
      green += p.r == 0 && p.g == 170 && p.b == 60;
      orange += p.r == 240 && p.g == 140 && p.b == 0;
      black += p.r == 0 && p.g == 0 && p.b == 0;
    }
  }
  EXPECT_GT(green, 1000);
  EXPECT_GT(orange, 100);
  EXPECT_GT(black, 1000);
}

TEST_F(PathIo, UnwritableTargetThrowsAndLeavesNothing) {
  EXPECT_THROW(write_path_geojson((dir_ / "missing_dir" / "p.geojson").string(), path_, common::Datum{}),
               std::runtime_error);
  EXPECT_FALSE(fs::exists(dir_ / "missing_dir"));
}

}  // namespace
}  // namespace orchard::planner::io
