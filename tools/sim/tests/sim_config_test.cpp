#include "tools/sim/sim_config.hpp"

#include <gtest/gtest.h>

#include <filesystem>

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
