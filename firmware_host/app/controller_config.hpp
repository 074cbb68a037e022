#pragma once
/// orchard-controller configuration: its own devices, gains and timeouts (config/controller.yaml),
/// the robot's antenna, limits and chassis bus (robot.yaml) and the site's datum (site.yaml),
/// plus `--set key=value` overrides, validated once.

#include <optional>
#include <string>
#include <vector>

#include "common/config.hpp"
#include "common/geodesy.hpp"
#include "common/path.hpp"
#include "description/description.hpp"
#include "firmware_host/core/controller.hpp"
#include "firmware_host/drivers/estop.hpp"
#include "firmware_host/drivers/serial_port.hpp"
#include "firmware_host/rt/control_loop.hpp"

namespace orchard::firmware {

struct AppConfig {
  SerialConfig gnss{"/dev/ttyUSB0", 115200, 500};
  std::string can_endpoint = "can0";       ///< robot.yaml chassis.can_endpoint (--can overrides)
  std::string chassis_protocol = "agilex_v2";  ///< robot.yaml chassis.protocol
  EstopConfig estop;
  LoopConfig loop;
  ControllerConfig controller;
  common::Datum datum;                     ///< site.yaml datum
  std::optional<double> geoid_separation_m;  ///< site.yaml (for GGA without a separation)
  common::PathLimits path_limits{.max_samples = 1'000'000};
  double path_resend_after_s = 0.2;        ///< PATH_REQUEST after this long without a chunk [s]
  double path_stall_timeout_s = 5.0;       ///< drop an incomplete path after this long [s]
  double commander_timeout_s = 0.0;        ///< stop if CONTROL_REQUESTs stop mid-path; 0 off [s]
  std::string lcm_url = "udpm://239.255.76.67:7667?ttl=0";
  std::string key_file = "/etc/orchard/lcm.key";  ///< security.key_file (lcm_adapt/signing.hpp)
  double signature_window_s = 2.0;         ///< security.window_s: accepted clock skew [s]
  double status_rate_hz = 4.0;             ///< CONTROLLER_STATUS rate (>= 2) [Hz]
  std::string log_level = "info";
};

/// Reads every key the reader has into `cfg` (absent keys keep their values); throws
/// common::ConfigError naming source, line and key for malformed or out-of-range values.
void read_config(const common::ConfigReader& reader, AppConfig& cfg);

/// The robot description's part of the controller core's config: the primary antenna's lever
/// arm and heading offset, speed, yaw-rate and acceleration limits (the one copy: the replay's
/// re-simulated controller takes it too).
void apply_robot(const description::RobotDescription& robot, ControllerConfig& controller);

/// The robot's and site's part of the controller's config (apply_robot, bus, datum).
void apply_description(const description::Description& d, AppConfig& cfg);

/// The front door: robot.yaml and site.yaml, then the controller's own file (may be empty:
/// defaults), then "key=value" overrides (robot./site. keys go to the descriptions), rejecting
/// unknown keys everywhere. Throws common::ConfigError.
AppConfig load_controller_config(const description::ConfigFiles& files,
                                 const std::vector<std::string>& overrides);

}  // namespace orchard::firmware
