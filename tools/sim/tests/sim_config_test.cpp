#include "tools/sim/sim_config.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "tests/support/test_dir.hpp"

#include "tests/support/shipped_config.hpp"

using orchard::common::ConfigError;
using orchard::common::ConfigReader;
using orchard::sim::load_sim_config;

TEST(SimConfig, TheShippedDefaultsLoadAndMatchTheStructs) {
  const std::string path = std::string(ORCHARD_SOURCE_DIR) + "/config/sim.yaml";
  ASSERT_TRUE(std::filesystem::exists(path)) << path;
  const ConfigReader r = ConfigReader::from_file(path);
  const orchard::sim::SimConfig c = load_sim_config(r);
  const orchard::sim::SimConfig d = load_sim_config(ConfigReader::from_string("{}", "empty"));
  EXPECT_TRUE(r.unused_keys().empty()) << r.unused_keys().front();
  EXPECT_DOUBLE_EQ(c.rtk.rate_hz, d.rtk.rate_hz);
  EXPECT_DOUBLE_EQ(c.plant.delay_s, d.plant.delay_s);
  EXPECT_DOUBLE_EQ(c.plant.surface.icr_expansion_per_radps, d.plant.surface.icr_expansion_per_radps);
  EXPECT_DOUBLE_EQ(c.rtk.floating.sigma_h_correlated_m, d.rtk.floating.sigma_h_correlated_m);
  EXPECT_EQ(c.can_endpoint, d.can_endpoint);
  EXPECT_TRUE(c.events.empty());
}

/// Built-in defaults equal the shipped files, every field: sim.yaml + robot.yaml + site.yaml.
TEST(SimConfig, DefaultsEqualShippedFilesEveryField) {
  const orchard::sim::SimConfig a = load_sim_config(orchard::description::ConfigFiles{}, {});
  const orchard::sim::SimConfig b =
      load_sim_config(orchard::test_support::shipped_config("sim.yaml"), {});
#define SAME(field) EXPECT_EQ(a.field, b.field) << #field
  SAME(datum.latitude_deg); SAME(datum.longitude_deg); SAME(datum.height_m);
  SAME(plant.track_width_m); SAME(plant.max_speed_mps); SAME(plant.max_yaw_rate_radps);
  SAME(plant.max_accel_mps2); SAME(plant.max_yaw_accel_radps2); SAME(plant.speed_lag_s);
  SAME(plant.yaw_rate_lag_s); SAME(plant.delay_s); SAME(plant.seed);
  SAME(plant.surface.name); SAME(plant.surface.icr_expansion_base);
  SAME(plant.surface.icr_expansion_per_radps); SAME(plant.surface.sideslip_gain_s);
  SAME(plant.surface.longitudinal_slip); SAME(plant.surface.roughness_yaw_rate_sigma_radps);
  SAME(plant.surface.roughness_lateral_sigma_mps); SAME(plant.surface.roughness_correlation_s);
  SAME(rtk.rate_hz); SAME(rtk.latency_s); SAME(rtk.primary_antenna_base_m);
  SAME(rtk.secondary_antenna_base_m); SAME(rtk.speed_sigma_mps); SAME(rtk.satellites);
  SAME(rtk.hdop); SAME(rtk.age_of_corrections_s); SAME(rtk.ground_height_m); SAME(rtk.seed);
  SAME(rtk.fixed.sigma_h_correlated_m); SAME(rtk.fixed.sigma_h_white_m); SAME(rtk.fixed.sigma_v_m);
  SAME(rtk.fixed.correlation_s); SAME(rtk.fixed.heading_sigma_deg);
  SAME(rtk.floating.sigma_h_correlated_m); SAME(rtk.floating.sigma_h_white_m);
  SAME(rtk.floating.sigma_v_m); SAME(rtk.floating.correlation_s); SAME(rtk.floating.heading_sigma_deg);
  SAME(nmea.talker); SAME(nmea.geoid_separation_m); SAME(nmea.station_id);
  SAME(chassis.command_timeout_s); SAME(chassis.system_state_hz); SAME(chassis.motion_state_hz);
  SAME(chassis.odometry_hz); SAME(chassis.actuator_hz); SAME(chassis.battery_v);
  SAME(chassis.sprocket_radius_m); SAME(chassis.gear_ratio);
  SAME(start.x_m); SAME(start.y_m); SAME(start.yaw_rad); SAME(events.size());
  SAME(can_endpoint); SAME(pty_link_file); SAME(lcm_url); SAME(truth_rate_hz);
  SAME(physics_step_s); SAME(duration_s); SAME(utc_start_us); SAME(seed);
#undef SAME
  // --set reaches the simulator's keys and the descriptions alike.
  const auto c = load_sim_config(orchard::description::ConfigFiles{},
                                 {"rtk.rate_hz=20", "robot.footprint.track_width_m=0.6", "seed=9"});
  EXPECT_DOUBLE_EQ(c.rtk.rate_hz, 20.0);
  EXPECT_DOUBLE_EQ(c.plant.track_width_m, 0.6);
  EXPECT_EQ(c.rtk.seed, 10u);
  EXPECT_THROW(load_sim_config(orchard::description::ConfigFiles{}, {"rtk.rate=20"}), ConfigError);
}

TEST(SimConfig, EventsSurfaceAndStart) {
  const auto c = load_sim_config(ConfigReader::from_string(
      "plant: {surface: {preset: loose_soil, longitudinal_slip: 0.1}}\n"
      "start: {x_m: 2, yaw_deg: 90}\n"
      "events:\n  - {kind: rtk_float, at_s: 3, duration_s: 2}\n  - {kind: estop, at_s: 9}\n",
      "t.yaml"));
  EXPECT_EQ(c.plant.surface.name, "loose_soil");
  EXPECT_DOUBLE_EQ(c.plant.surface.longitudinal_slip, 0.1);
  EXPECT_NEAR(c.start.yaw_rad, 1.5707963, 1e-6);
  ASSERT_EQ(c.events.size(), 2u);
  EXPECT_TRUE(std::isinf(c.events[1].duration_s));
}

TEST(SimConfig, ErrorsNameFileLineAndKey) {
  try {
    load_sim_config(ConfigReader::from_string("rtk:\n  rate_hz: 50\n", "bad.yaml"));
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("bad.yaml"), std::string::npos) << m;
    EXPECT_NE(m.find("rate_hz"), std::string::npos) << m;
    EXPECT_NE(m.find(":2"), std::string::npos) << m;
  }
  EXPECT_THROW(load_sim_config(ConfigReader::from_string("events: [{kind: meteor, at_s: 1}]", "e")),
               ConfigError);
  EXPECT_THROW(load_sim_config(ConfigReader::from_string("can_endpoint: can0", "e")), ConfigError);
  EXPECT_THROW(load_sim_config(ConfigReader::from_string("plant: {surface: {preset: ice}}", "e")),
               ConfigError);
}

// sim.yaml's surface keys survive a --set of another surface key (the --set pass reads the
// surface again; it must not re-apply the preset over what sim.yaml set).
TEST(SimConfig, ASetKeepsTheSurfaceKeysOfSimYaml) {
  const orchard::test_support::TestDir dir("sim_config");
  std::ofstream(dir / "sim.yaml") << "plant: {surface: {preset: loose_soil, longitudinal_slip: 0.1}}\n";
  orchard::description::ConfigFiles files;
  files.config = dir.file("sim.yaml");
  const auto c = load_sim_config(files, {"plant.surface.sideslip_gain_s=0.2"});
  EXPECT_EQ(c.plant.surface.name, "loose_soil");
  EXPECT_DOUBLE_EQ(c.plant.surface.longitudinal_slip, 0.1);
  EXPECT_DOUBLE_EQ(c.plant.surface.sideslip_gain_s, 0.2);
  // A preset given by --set still replaces the surface.
  const auto p = load_sim_config(files, {"plant.surface.preset=concrete"});
  EXPECT_EQ(p.plant.surface.name, "concrete");
  EXPECT_DOUBLE_EQ(p.plant.surface.icr_expansion_base, 1.02);
}
