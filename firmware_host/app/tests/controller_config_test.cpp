#include "firmware_host/app/controller_config.hpp"

#include <gtest/gtest.h>

#include <string>
#include <utility>

#include "tests/support/error_of.hpp"
#include "tests/support/shipped_config.hpp"

namespace orchard::firmware {
namespace {

const description::ConfigFiles kShipped = test_support::shipped_config("controller.yaml");
const std::string& kDefaultConfig = kShipped.config;

/// The message of the ConfigError `f` throws, or "(no error)".
template <class F>
std::string config_error(F&& f) {
  return test_support::error_of<common::ConfigError>(std::forward<F>(f));
}

AppConfig load_config(const std::string& path, const std::vector<std::string>& overrides) {
  return load_controller_config({path, kShipped.description}, overrides);
}

TEST(ControllerConfig, ShippedFileLoadsWithPaperGains) {
  const AppConfig c = load_config(kDefaultConfig, {});
  EXPECT_DOUBLE_EQ(c.controller.pure_pursuit.lookahead_base_m, 1.0);
  EXPECT_DOUBLE_EQ(c.controller.pure_pursuit.lookahead_gain_s, 1.0);
  EXPECT_DOUBLE_EQ(c.controller.pure_pursuit.integral_gain, 0.5);
  EXPECT_DOUBLE_EQ(c.loop.rate_hz, 50.0);
  EXPECT_EQ(c.can_endpoint, "can0");
  EXPECT_EQ(c.estop.chip, "none");
  EXPECT_DOUBLE_EQ(c.datum.latitude_deg, 37.07420);
  EXPECT_DOUBLE_EQ(c.controller.antenna.primary_x_m, -0.5);
}

TEST(ControllerConfig, ShippedEstimatorAndLqrSectionsEqualTheStructDefaults) {
  const AppConfig c = load_config(kDefaultConfig, {});
  const ControllerConfig d;
  EXPECT_EQ(c.controller.law, TrackingLaw::kLateralLqr);
  EXPECT_TRUE(c.controller.estimator_enabled);
  EXPECT_DOUBLE_EQ(c.controller.lqr.weight_lateral, d.lqr.weight_lateral);
  EXPECT_DOUBLE_EQ(c.controller.lqr.weight_omega, d.lqr.weight_omega);
  EXPECT_DOUBLE_EQ(c.controller.lqr.curvature_preview_s, d.lqr.curvature_preview_s);
  EXPECT_DOUBLE_EQ(c.controller.estimator.yaw_noise_rad2pm, d.estimator.yaw_noise_rad2pm);
  EXPECT_NEAR(c.controller.estimator.heading_sigma_rad, d.estimator.heading_sigma_rad, 2e-5);
  EXPECT_DOUBLE_EQ(c.controller.estimator.gnss_min_latency_s, d.estimator.gnss_min_latency_s);
  EXPECT_DOUBLE_EQ(c.controller.safety.max_position_sigma_m, d.safety.max_position_sigma_m);
  EXPECT_DOUBLE_EQ(c.controller.safety.estimator_gnss_timeout_s,
                   d.safety.estimator_gnss_timeout_s);
}

TEST(ControllerConfig, ThePapersControllerIsSelectable) {
  const AppConfig c =
      load_config(kDefaultConfig, {"control_law=pure_pursuit", "estimator.enabled=false"});
  EXPECT_EQ(c.controller.law, TrackingLaw::kPurePursuit);
  EXPECT_FALSE(c.controller.estimator_enabled);
  const std::string what =
      config_error([] { load_config(kDefaultConfig, {"control_law=stanley"}); });
  EXPECT_NE(what.find("control_law"), std::string::npos) << what;
}

TEST(ControllerConfig, OverridesApply) {
  const AppConfig c = load_config(kDefaultConfig, {"gnss.device=/dev/pts/7", "loop.rate_hz=200",
                                                   "robot.chassis.can_endpoint=unix:/tmp/bus.sock",
                                                   "safety.allow_rtk_float=true",
                                                   "robot.frames.heading_offset_deg=90"});
  EXPECT_EQ(c.gnss.device, "/dev/pts/7");
  EXPECT_DOUBLE_EQ(c.loop.rate_hz, 200.0);
  EXPECT_EQ(c.can_endpoint, "unix:/tmp/bus.sock");
  EXPECT_TRUE(c.controller.safety.allow_rtk_float);
  EXPECT_NEAR(c.controller.antenna.heading_offset_rad, M_PI / 2, 1e-12);
  EXPECT_DOUBLE_EQ(c.controller.pure_pursuit.integral_gain, 0.5);  // untouched
}

TEST(ControllerConfig, ErrorsNameSourceLineAndKey) {
  const std::string rate =
      config_error([] { load_config(kDefaultConfig, {"loop.rate_hz=5000"}); });
  EXPECT_NE(rate.find("--set"), std::string::npos) << rate;
  EXPECT_NE(rate.find("loop.rate_hz"), std::string::npos) << rate;
  const std::string baud = config_error([] { load_config(kDefaultConfig, {"gnss.baud=12345"}); });
  EXPECT_NE(baud.find("gnss.baud"), std::string::npos) << baud;
  const std::string misspelt =  // a misspelt --set key
      config_error([] { load_config(kDefaultConfig, {"pure_pursuit.lookahed_base_m=1"}); });
  EXPECT_NE(misspelt.find("pure_pursuit.lookahed_base_m"), std::string::npos) << misspelt;
  EXPECT_THROW(load_config(kDefaultConfig, {"nonsense"}), common::ConfigError);
  EXPECT_THROW(load_config(kDefaultConfig, {"safety.min_fix_quality=fixed"}), common::ConfigError);
}

/// The ConfigError that read_config raises on `yaml` (named `source`), or "(no error)".
std::string read_error(const std::string& yaml, const std::string& source) {
  AppConfig c;
  return config_error([&] { read_config(common::ConfigReader::from_string(yaml, source), c); });
}

TEST(ControllerConfig, FileErrorNamesLine) {
  const std::string what =
      read_error("loop:\n  rate_hz: 50\npure_pursuit:\n  integral_gain: -1\n", "test.yaml");
  EXPECT_NE(what.find("test.yaml:4"), std::string::npos) << what;
  EXPECT_NE(what.find("pure_pursuit.integral_gain"), std::string::npos) << what;
}

// The probe: NaN in these keys passed every range check and --check-config said OK; with
// NaN GNSS timeouts the robot drove 8 s without GNSS. Every key, every non-finite spelling, from
// the file and from --set, is refused with its name.
TEST(ControllerConfig, NonFiniteSafetyKeysAreRefused) {
  for (const char* key : {"safety.gnss_timeout_s", "safety.heading_timeout_s",
                          "safety.max_lateral_error_m", "loop.rate_hz"}) {
    for (const char* value : {".nan", ".inf", "-.inf"}) {
      const std::string what =
          config_error([&] { load_config(kDefaultConfig, {std::string(key) + "=" + value}); });
      EXPECT_NE(what.find(std::string("key '") + key + "': expected a finite number"),
                std::string::npos) << what;
    }
  }
  EXPECT_EQ(read_error("loop:\n  rate_hz: 50\nsafety:\n  gnss_timeout_s: .nan\n", "nan.yaml"),
            "nan.yaml:4: key 'safety.gnss_timeout_s': expected a finite number, got '.nan'");
}

TEST(ControllerConfig, ADirectoryIsNotAConfig) {
  EXPECT_THROW(load_config(std::string(ORCHARD_SOURCE_DIR) + "/config", {}), common::ConfigError);
}

}  // namespace
}  // namespace orchard::firmware
