#pragma once
/// orchard-controller configuration: every device, gain, limit, timeout and the datum, read
/// from YAML (config/controller.yaml) plus `--set key=value` overrides, validated once.

#include <string>
#include <vector>

#include "common/config.hpp"
#include "common/geodesy.hpp"
#include "common/path.hpp"
#include "firmware_host/core/controller.hpp"
#include "firmware_host/drivers/estop.hpp"
#include "firmware_host/drivers/serial_port.hpp"
#include "firmware_host/rt/control_loop.hpp"

namespace orchard::firmware {

struct AppConfig {
  SerialConfig gnss{"/dev/ttyUSB0", 115200, 500};
  std::string can_endpoint = "can0";       ///< "can0" or "unix:/path/to/bus.sock"
  std::string chassis_protocol = "agilex_v2";
  EstopConfig estop;
  LoopConfig loop;
  ControllerConfig controller;
  common::Datum datum;
  common::PathLimits path_limits{.max_samples = 1'000'000};
  double path_resend_after_s = 0.2;        ///< PATH_REQUEST after this long without a chunk [s]
  double path_stall_timeout_s = 5.0;       ///< drop an incomplete path after this long [s]
  double commander_timeout_s = 0.0;        ///< stop if CONTROL_REQUESTs stop mid-path; 0 off [s]
  std::string lcm_url = "udpm://239.255.76.67:7667?ttl=0";
  double status_rate_hz = 4.0;             ///< CONTROLLER_STATUS rate (>= 2) [Hz]
  std::string log_level = "info";
};

/// Reads every key the reader has into `cfg` (absent keys keep their values); throws
/// common::ConfigError naming source, line and key for malformed or out-of-range values.
void read_config(const common::ConfigReader& reader, AppConfig& cfg);

/// Loads `path` (may be empty: defaults), then applies "key=value" overrides (dotted keys,
/// YAML values), rejecting unknown keys in either. Throws common::ConfigError.
AppConfig load_config(const std::string& path, const std::vector<std::string>& overrides);

/// Builds a YAML document from "a.b=value" lines (the override syntax).
std::string overrides_to_yaml(const std::vector<std::string>& overrides);

}  // namespace orchard::firmware
