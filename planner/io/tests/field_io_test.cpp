#include "planner/io/field_io.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "common/config.hpp"

namespace orchard::planner::io {
namespace {

std::string error_of(const std::string& text) {
  try {
    parse_field_yaml(text, "field.yaml");
  } catch (const common::ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(FieldIo, ReadsEnuRows) {
  const FieldFile f = parse_field_yaml(
      "frame: enu\nrows:\n  - name: a\n    points: [{x: 1, y: 2}, {x: 1, y: 20}]\n"
      "  - name: b\n    points:\n      - {x: 4, y: 2}\n      - {x: 4.5, y: 11}\n      - {x: 4, y: 20}\n",
      "f.yaml");
  ASSERT_EQ(f.rows.size(), 2u);
  EXPECT_EQ(f.rows[1].name, "b");
  ASSERT_EQ(f.rows[1].points_m.size(), 3u);
  EXPECT_DOUBLE_EQ(f.rows[1].points_m[1].x(), 4.5);
  EXPECT_FALSE(f.latlon);
}

TEST(FieldIo, LatLonThroughDatum) {
  // One row through the datum itself, one 0.0001 deg of longitude east (about 8.9 m here).
  const FieldFile f = parse_field_yaml(
      "frame: latlon\ndatum: {latitude_deg: 37.0742, longitude_deg: 117.91777}\nrows:\n"
      "  - points: [{lat: 37.0742, lon: 117.91777}, {lat: 37.0743, lon: 117.91777}]\n"
      "  - points: [{lat: 37.0742, lon: 117.91787}, {lat: 37.0743, lon: 117.91787}]\n",
      "f.yaml");
  ASSERT_EQ(f.rows.size(), 2u);
  EXPECT_NEAR(f.rows[0].points_m[0].norm(), 0.0, 1e-6);
  EXPECT_NEAR(f.rows[0].points_m[1].y(), 11.09, 0.02);  // 0.0001 deg latitude
  EXPECT_NEAR(f.rows[1].points_m[0].x(), 8.88, 0.02);   // 0.0001 deg * cos(37.07 deg)
}

TEST(FieldIo, ErrorsNameFileLineAndKey) {
  EXPECT_NE(error_of("rows:\n  - points: [{x: 1, y: 2}, {x: 1}]\n  - points: [{x: 4, y: 2}, {x: 4, y: 9}]\n").find("field.yaml:2"), std::string::npos);
  EXPECT_NE(error_of("rows:\n  - points: [{x: 1, y: 2}, {x: 1}]\n  - points: [{x: 4, y: 2}, {x: 4, y: 9}]\n").find("rows[0].points[1].y"), std::string::npos)
      << error_of("rows:\n  - points: [{x: 1, y: 2}, {x: 1}]\n  - points: [{x: 4, y: 2}, {x: 4, y: 9}]\n");
  EXPECT_NE(error_of("frame: utm\nrows: []\n").find("frame"), std::string::npos);
  EXPECT_NE(error_of("frame: enu\n").find("rows"), std::string::npos);
  EXPECT_NE(error_of("rows:\n  - points: [{x: 1, y: 2}, {x: 1, y: 3}]\n").find("two rows"), std::string::npos);
  EXPECT_NE(error_of("frame: latlon\nrows:\n  - points: [{lat: 1, lon: 2}]\n").find("datum"), std::string::npos);
  EXPECT_NE(error_of("rows:\n  - points: [{x: one, y: 2}, {x: 1, y: 3}]\n  - points: [{x: 4, y: 2}, {x: 4, y: 9}]\n").find("number"), std::string::npos);
}

TEST(FieldIo, WriteThenRead) {
  const std::string p = (std::filesystem::temp_directory_path() / "orchard_field_rt.yaml").string();
  const std::vector<Row> rows = {{"r0", {{0.5, 1.25}, {0.5, 30.0}}}, {"r1", {{3.5, 1.25}, {3.5, 30.0}}}};
  write_field_yaml(p, rows);
  const FieldFile f = read_field_yaml(p);
  ASSERT_EQ(f.rows.size(), 2u);
  EXPECT_EQ(f.rows[1].name, "r1");
  EXPECT_EQ(f.rows[1].points_m[1], rows[1].points_m[1]);
  std::filesystem::remove(p);
}

}  // namespace
}  // namespace orchard::planner::io
