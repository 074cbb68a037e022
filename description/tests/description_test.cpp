#include "description/description.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include "tests/support/error_of.hpp"

namespace orchard::description {
namespace {

namespace fs = std::filesystem;
const std::string kRobot = std::string(ORCHARD_SOURCE_DIR) + "/config/robot.yaml";
const std::string kSite = std::string(ORCHARD_SOURCE_DIR) + "/config/site.yaml";

void expect_same(const RobotDescription& a, const RobotDescription& b) {
  EXPECT_EQ(a.T_base_lidar.xyz_m, b.T_base_lidar.xyz_m);
  EXPECT_EQ(a.T_base_lidar.rpy_rad, b.T_base_lidar.rpy_rad);
  EXPECT_EQ(a.primary_antenna_base_m, b.primary_antenna_base_m);
  EXPECT_EQ(a.secondary_antenna_base_m, b.secondary_antenna_base_m);
  EXPECT_EQ(a.heading_offset_deg, b.heading_offset_deg);
  EXPECT_EQ(a.length_m, b.length_m);
  EXPECT_EQ(a.width_m, b.width_m);
  EXPECT_EQ(a.track_width_m, b.track_width_m);
  EXPECT_EQ(a.r_min_m, b.r_min_m);
  EXPECT_EQ(a.max_speed_mps, b.max_speed_mps);
  EXPECT_EQ(a.max_yaw_rate_radps, b.max_yaw_rate_radps);
  EXPECT_EQ(a.accel_mps2, b.accel_mps2);
  EXPECT_EQ(a.decel_mps2, b.decel_mps2);
  EXPECT_EQ(a.can_endpoint, b.can_endpoint);
  EXPECT_EQ(a.chassis_protocol, b.chassis_protocol);
}

void expect_same(const SiteDescription& a, const SiteDescription& b) {
  EXPECT_EQ(a.datum.latitude_deg, b.datum.latitude_deg);
  EXPECT_EQ(a.datum.longitude_deg, b.datum.longitude_deg);
  EXPECT_EQ(a.datum.height_m, b.datum.height_m);
  EXPECT_EQ(a.geoid_separation_m, b.geoid_separation_m);
  EXPECT_EQ(a.field_file, b.field_file);
}

/// The shipped files hold every key (a key missing from them would not be compared).
TEST(Description, ShippedFilesEqualBuiltInDefaults) {
  const common::ConfigReader robot = common::ConfigReader::from_file(kRobot);
  for (const char* key : {"frames.T_base_lidar.xyz_m", "frames.T_base_lidar.rpy_rad",
                          "frames.primary_antenna_base_m", "frames.secondary_antenna_base_m",
                          "frames.heading_offset_deg", "footprint.length_m", "footprint.width_m",
                          "footprint.track_width_m", "footprint.r_min_m", "limits.max_speed_mps",
                          "limits.max_yaw_rate_radps", "limits.accel_mps2", "limits.decel_mps2",
                          "chassis.can_endpoint", "chassis.protocol"}) {
    EXPECT_TRUE(robot.has(key)) << key;
  }
  const Description defaults = load_description({});
  const Description shipped = load_description({kRobot, kSite});
  expect_same(defaults.robot, shipped.robot);
  expect_same(defaults.site, shipped.site);
}

TEST(Description, OverridesGoToTheirDescription) {
  const SplitOverrides s = split_overrides({"robot.limits.max_speed_mps=1.2", "site.field_file=f.yaml",
                                            "loop.rate_hz=100"});
  ASSERT_EQ(s.robot.size(), 1u);
  EXPECT_EQ(s.robot[0], "limits.max_speed_mps=1.2");
  EXPECT_EQ(s.site[0], "field_file=f.yaml");
  EXPECT_EQ(s.own[0], "loop.rate_hz=100");
  const Description d = load_description(
      {kRobot, kSite}, {"robot.limits.max_speed_mps=1.2", "site.geoid_separation_m=-7.25",
                        "robot.frames.primary_antenna_base_m=[-0.4, 0.1, 0.9]", "loop.rate_hz=100"});
  EXPECT_DOUBLE_EQ(d.robot.max_speed_mps, 1.2);
  ASSERT_TRUE(d.site.geoid_separation_m.has_value());
  EXPECT_DOUBLE_EQ(*d.site.geoid_separation_m, -7.25);
  EXPECT_EQ(d.robot.primary_antenna_base_m, Eigen::Vector3d(-0.4, 0.1, 0.9));
}

std::string error_of(const DescriptionFiles& files, const std::vector<std::string>& set = {}) {
  return test_support::error_of<common::ConfigError>([&] { load_description(files, set); });
}

TEST(Description, ErrorsNameFileLineAndKey) {
  const fs::path dir = fs::path(testing::TempDir()) / ("description_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir / name) << text;
    return (dir / name).string();
  };
  const std::string bad_speed = write("speed.yaml", "limits:\n  max_speed_mps: 40\n");
  EXPECT_NE(error_of({bad_speed, ""}).find("speed.yaml:2"), std::string::npos) << error_of({bad_speed, ""});
  EXPECT_NE(error_of({bad_speed, ""}).find("limits.max_speed_mps"), std::string::npos);
  const std::string typo = write("typo.yaml", "footprint:\n  widht_m: 0.7\n");
  EXPECT_NE(error_of({typo, ""}).find("footprint.widht_m: unknown key"), std::string::npos)
      << error_of({typo, ""});
  const std::string arm = write("arm.yaml", "frames:\n  primary_antenna_base_m: [1, 2]\n");
  EXPECT_NE(error_of({arm, ""}).find("expected 3 numbers"), std::string::npos);
  const std::string same = write("same.yaml", "frames:\n  secondary_antenna_base_m: [-0.5, 0.0, 1.2]\n");
  EXPECT_NE(error_of({same, ""}).find("5 cm apart"), std::string::npos);
  const std::string lat = write("lat.yaml", "datum:\n  latitude_deg: 95\n");
  EXPECT_NE(error_of({"", lat}).find("lat.yaml:2"), std::string::npos) << error_of({"", lat});
  EXPECT_NE(error_of({}, {"robot.limits.max_speed_mps"}).find("expected key=value"), std::string::npos);
  EXPECT_NE(error_of({}, {"site.datum.latitude_deg=north"}).find("--set site."), std::string::npos);
  EXPECT_NE(error_of({"/nonexistent/robot.yaml", ""}).find("/nonexistent/robot.yaml"),
            std::string::npos);
  fs::remove_all(dir);
}

TEST(Description, MovedKeysSayWhere) {
  const common::ConfigReader r =
      common::ConfigReader::from_string("antenna:\n  primary_x_m: -0.5\n", "controller.yaml");
  const std::string what = test_support::error_of<common::ConfigError>([&] { reject_unknown(r); });
  EXPECT_NE(what.find("moved to robot.yaml"), std::string::npos) << what;
  EXPECT_NE(what.find("controller.yaml:2"), std::string::npos) << what;
}

TEST(Description, DatumHelpers) {
  EXPECT_TRUE(same_datum({37.0742, 117.91777, 0.0}, {37.0742, 117.91777, 0.0004}));
  EXPECT_FALSE(same_datum({37.0742, 117.91777, 0.0}, {37.0743, 117.91777, 0.0}));
  EXPECT_FALSE(same_datum({37.0742, 117.91777, 0.0}, {37.0742, 117.91777, 0.5}));
  EXPECT_EQ(datum_text({37.0742, 117.91777, 1.5}), "lat 37.07420000, lon 117.91777000, h 1.500 m");
  // The pose: yaw 90 deg maps x to y.
  Pose3 p{Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(0, 0, M_PI / 2)};
  EXPECT_TRUE((p.isometry() * Eigen::Vector3d(1, 0, 0)).isApprox(Eigen::Vector3d(0, 1, 1), 1e-12));
}

}  // namespace
}  // namespace orchard::description
