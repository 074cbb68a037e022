#include "common/ouster_metadata.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <utility>

#include "tests/support/error_of.hpp"

namespace orchard::common {
namespace {

std::string data_file(const std::string& name) {
  return std::string(ORCHARD_TEST_DATA_DIR) + "/lidar/ouster/" + name;
}

/// A sensor's metadata file of the shared data as we read it, beside the same file as plain
/// JSON (the reference); nullopt when the shared data is absent.
std::optional<std::pair<OusterMetadata, nlohmann::json>> read_shared(const std::string& name) {
  const std::string path = data_file(name);
  if (!std::filesystem::exists(path)) return std::nullopt;
  std::ifstream in(path);
  return std::pair{read_ouster_metadata(path), nlohmann::json::parse(in)};
}

TEST(OusterMetadata, Os164LegacyLayoutTakesSdkDefaults) {
  const auto file = read_shared("OS-1-64_sensor_config_reduced.json");
  if (!file) GTEST_SKIP() << "shared data absent: " << data_file("");
  const auto& [m, j] = *file;
  ASSERT_EQ(m.beam_altitude_deg.size(), 64u);
  for (std::size_t i = 0; i < 64; ++i) {
    EXPECT_DOUBLE_EQ(m.beam_altitude_deg[i], j["beam_altitude_angles"][i].get<double>());
    EXPECT_DOUBLE_EQ(m.beam_azimuth_deg[i], j["beam_azimuth_angles"][i].get<double>());
  }
  EXPECT_DOUBLE_EQ(m.beam_altitude_deg.front(), 16.46);
  EXPECT_DOUBLE_EQ(m.beam_altitude_deg.back(), -16.75);
  EXPECT_EQ(m.columns_per_frame, 1024);
  EXPECT_EQ(m.frequency_hz, 10);
  EXPECT_EQ(m.pixels_per_column, 64);
  EXPECT_EQ(m.columns_per_packet, 16);
  EXPECT_EQ(m.udp_profile_lidar, OusterUdpProfile::kLegacy);
  // Ouster SDK default staggering at 1024 columns: 18, 12, 6, 0 repeating.
  ASSERT_EQ(m.pixel_shift_by_row.size(), 64u);
  EXPECT_EQ(m.pixel_shift_by_row[0], 18);
  EXPECT_EQ(m.pixel_shift_by_row[3], 0);
  EXPECT_EQ(m.pixel_shift_by_row[61], 12);
  EXPECT_DOUBLE_EQ(m.lidar_origin_to_beam_origin_mm, 12.163);
  EXPECT_NEAR(m.T_sensor_lidar().translation().z(), 0.03618, 1e-12);
  EXPECT_FALSE(m.defaulted_keys.empty());
  EXPECT_NEAR(m.altitude_rad(0), 16.46 * M_PI / 180.0, 1e-12);
}

TEST(OusterMetadata, Os132V2LayoutReadsDataFormat) {
  const auto file = read_shared("OS-1-32-G_v2.1.1_1024x10.json");
  if (!file) GTEST_SKIP() << "shared data absent: " << data_file("");
  const auto& [m, j] = *file;
  ASSERT_EQ(m.beam_altitude_deg.size(), 32u);
  EXPECT_EQ(m.prod_line, "OS-1-32-G");
  EXPECT_EQ(m.pixels_per_column, 32);
  EXPECT_EQ(m.columns_per_packet, 16);
  EXPECT_EQ(m.columns_per_frame, 1024);
  const auto& shift = j["data_format"]["pixel_shift_by_row"];
  ASSERT_EQ(m.pixel_shift_by_row.size(), shift.size());
  for (std::size_t i = 0; i < shift.size(); ++i) EXPECT_EQ(m.pixel_shift_by_row[i], shift[i].get<int>());
  EXPECT_DOUBLE_EQ(m.lidar_origin_to_beam_origin_mm, 15.806);
  const Eigen::Isometry3d T = m.T_sensor_lidar();
  EXPECT_DOUBLE_EQ(T.linear()(0, 0), -1.0);
  EXPECT_DOUBLE_EQ(T.linear()(1, 1), -1.0);
  EXPECT_NEAR(T.translation().z(), 0.03618, 1e-12);
  EXPECT_EQ(m.udp_profile_lidar, OusterUdpProfile::kLegacy);  // v2.1.1 file has no profile key
  EXPECT_TRUE(m.defaulted_keys.empty());
}

TEST(OusterMetadata, NestedLayoutIsRead) {
  const std::string text = R"({
    "sensor_info": {"prod_line": "OS-1-64"},
    "beam_intrinsics": {"beam_altitude_angles": [1.0, -1.0], "beam_azimuth_angles": [0.5, -0.5],
                        "lidar_origin_to_beam_origin_mm": 15.8},
    "lidar_intrinsics": {"lidar_to_sensor_transform": [-1,0,0,0, 0,-1,0,0, 0,0,1,38.2, 0,0,0,1]},
    "config_params": {"lidar_mode": "2048x10", "udp_profile_lidar": "RNG15_RFL8_NIR8"},
    "lidar_data_format": {"pixels_per_column": 2, "columns_per_packet": 16,
                          "columns_per_frame": 2048, "pixel_shift_by_row": [24, 0]}})";
  const OusterMetadata m = parse_ouster_metadata(text, "nested.json");
  EXPECT_EQ(m.columns_per_frame, 2048);
  EXPECT_EQ(m.udp_profile_lidar, OusterUdpProfile::kRng15Rfl8Nir8);
  EXPECT_EQ(m.pixel_shift_by_row, (std::vector<int>{24, 0}));
  EXPECT_NEAR(m.T_sensor_lidar().translation().z(), 0.0382, 1e-12);
  EXPECT_EQ(m.prod_line, "OS-1-64");
}

TEST(OusterMetadata, ErrorsNameFileAndKey) {
  auto message = [](const std::string& text) {
    return test_support::error_of<OusterMetadataError>(
        [&] { parse_ouster_metadata(text, "bad.json"); });
  };
  EXPECT_NE(message(R"({"beam_azimuth_angles": [0]})").find("bad.json: key 'beam_altitude_angles'"),
            std::string::npos);
  EXPECT_NE(message(R"({"beam_altitude_angles": [0, 1], "beam_azimuth_angles": [0]})")
                .find("beam_azimuth_angles"),
            std::string::npos);
  EXPECT_NE(message(R"({"beam_altitude_angles": [0], "beam_azimuth_angles": [0],
                        "lidar_mode": "fast"})")
                .find("lidar_mode"),
            std::string::npos);
  EXPECT_NE(message(R"({"beam_altitude_angles": [0], "beam_azimuth_angles": [0],
      "data_format": {"pixel_shift_by_row": [0], "udp_profile_lidar": "XYZ"}})")
                .find("udp_profile_lidar"),
            std::string::npos);
  EXPECT_NE(message("{not json").find("bad.json: not valid JSON"), std::string::npos);
  EXPECT_THROW(read_ouster_metadata("/nonexistent/meta.json"), OusterMetadataError);
}

// fuzz_ouster: a number beyond double's range makes nlohmann throw out_of_range (406), which is
// not a parse_error; it must still come back as OusterMetadataError naming the file.
TEST(OusterMetadata, NumberOutOfDoubleRangeIsAMetadataError) {
  for (const std::string text : {R"({"beam_altitude_angles": [15.33E99999999]})",
                                 R"([[15.32999999999999999E99999999, 0]])"}) {
    const std::string what = test_support::error_of<OusterMetadataError>(
        [&] { parse_ouster_metadata(text, "huge.json"); });
    EXPECT_NE(what.find("huge.json: not valid JSON"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace orchard::common
