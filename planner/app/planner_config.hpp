#pragma once
/// orchard-planner's configuration file (config/planner.yaml): every PlannerConfig field, the
/// datum and the service options, validated at start with errors naming file, line and key.

#include <string>

#include "common/geodesy.hpp"
#include "planner/core/planner.hpp"
#include "planner/core/row_detection.hpp"

namespace orchard::planner::app {

struct ServiceConfig {
  std::string lcm_url = "udpm://239.255.76.67:7667?ttl=0";
  double republish_period_s = 2.0;  ///< re-send the latest PATH this often (0: never) [s]
};

struct AppConfig {
  PlannerConfig planner;
  RowDetectionConfig rows;
  common::Datum datum;
  ServiceConfig service;
};

/// Reads the file over the defaults; unknown keys are errors. Throws common::ConfigError.
AppConfig load_app_config(const std::string& path);
/// The same from text (`source_name` stands for the file name in errors).
AppConfig parse_app_config(const std::string& text, const std::string& source_name);

/// Parses "x,y,yaw" (metres, metres, radians); throws std::invalid_argument naming `what`.
Pose2 parse_pose(const std::string& text, const std::string& what);

}  // namespace orchard::planner::app
