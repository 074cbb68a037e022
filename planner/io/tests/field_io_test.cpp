#include "planner/io/field_io.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "common/config.hpp"
#include "tests/support/test_dir.hpp"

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

// The probe: unknown keys and duplicate row ids were accepted.
TEST(FieldIo, UnknownKeysDuplicateRowsAndNonFiniteNumbersAreRefused) {
  const std::string two_rows =
      "  - {name: a, id: 1, points: [{x: 1, y: 2}, {x: 1, y: 20}]}\n"
      "  - {name: b, id: 2, points: [{x: 4, y: 2}, {x: 4, y: 20}]}\n";
  EXPECT_EQ(error_of("rows:\n" + two_rows + "row_spacing: 3\n"),
            "field.yaml:4: row_spacing: unknown key (misspelt?)");
  EXPECT_EQ(error_of("rows:\n  - {name: a, widht: 1, points: [{x: 1, y: 2}, {x: 1, y: 20}]}\n"
                     "  - {name: b, points: [{x: 4, y: 2}, {x: 4, y: 20}]}\n"),
            "field.yaml:2: rows[0].widht: unknown key (misspelt?)");
  EXPECT_NE(error_of("rows:\n  - {name: a, points: [{x: 1, y: 2, z: 0}, {x: 1, y: 20}]}\n"
                     "  - {name: b, points: [{x: 4, y: 2}, {x: 4, y: 20}]}\n")
                .find("rows[0].points[0].z: unknown key"),
            std::string::npos);
  EXPECT_EQ(error_of("rows:\n  - {name: a, id: 1, points: [{x: 1, y: 2}, {x: 1, y: 20}]}\n"
                     "  - {name: b, id: 1, points: [{x: 4, y: 2}, {x: 4, y: 20}]}\n"),
            "field.yaml:3: key 'rows[1].id': duplicate row id '1' (also rows[0])");
  EXPECT_EQ(error_of("rows:\n  - {name: a, points: [{x: 1, y: 2}, {x: 1, y: 20}]}\n"
                     "  - {name: a, points: [{x: 4, y: 2}, {x: 4, y: 20}]}\n"),
            "field.yaml:3: key 'rows[1].name': duplicate row name 'a' (also rows[0])");
  EXPECT_NE(error_of("rows:\n  - {name: a, points: [{x: 1, y: .nan}, {x: 1, y: 20}]}\n"
                     "  - {name: b, points: [{x: 4, y: 2}, {x: 4, y: .inf}]}\n")
                .find("rows[0].points[0].y': expected a finite number"),
            std::string::npos);
}

TEST(FieldIo, TheVineyardsDescriptionKeysAreRead) {
  const FieldFile f = parse_field_yaml(
      "datum: {latitude_deg: 37.0742, longitude_deg: 117.91777, height_m: 0}\nframe: enu\n"
      "row_spacing_m: 3\nheadland_m: 8\ncanopy_width_m: 0.8\n"
      "boundary: [{x: 0, y: 0}, {x: 9, y: 0}, {x: 9, y: 30}, {x: 0, y: 30}]\nrows:\n"
      "  - {name: r0, id: 0, points: [{x: 3, y: 8}, {x: 3, y: 22}]}\n"
      "  - {name: r1, id: 1, points: [{x: 6, y: 8}, {x: 6, y: 22}]}\n",
      "vineyard.yaml");
  EXPECT_DOUBLE_EQ(f.row_spacing_m, 3.0);
  EXPECT_DOUBLE_EQ(f.headland_m, 8.0);
  EXPECT_DOUBLE_EQ(f.canopy_width_m, 0.8);
  ASSERT_EQ(f.boundary_m.size(), 4u);
  EXPECT_DOUBLE_EQ(f.boundary_m[2].y(), 30.0);
  EXPECT_EQ(f.rows.size(), 2u);
}

TEST(FieldIo, WriteThenRead) {
  const test_support::TestDir dir;
  const std::string p = dir.file("field_rt.yaml");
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
