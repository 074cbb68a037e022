#pragma once
/// orchard-planner's configuration: its own tuning (config/planner.yaml), the robot's footprint
/// and turning radius (robot.yaml), the site's datum and field file (site.yaml), validated at
/// start with errors naming file, line and key.

#include <string>
#include <vector>

#include "common/geodesy.hpp"
#include "description/description.hpp"
#include "planner/app/map_datum.hpp"
#include "planner/core/planner.hpp"
#include "planner/core/row_detection.hpp"

namespace orchard::planner::app {

struct ServiceConfig {
  std::string lcm_url = "udpm://239.255.76.67:7667?ttl=0";
  double republish_period_s = 2.0;  ///< re-send the latest PATH this often (0: never) [s]
  std::string key_file = "/etc/orchard/lcm.key";  ///< security.key_file (lcm_adapt/signing.hpp)
  double signature_window_s = 2.0;  ///< security.window_s: accepted clock skew [s]
};

struct AppConfig {
  PlannerConfig planner;
  RowDetectionConfig rows;
  common::Datum datum;        ///< site.yaml datum: the frame of the paths it writes
  std::string field_file;     ///< site.yaml field_file ("" = detect rows; --field overrides)
  MapDatumConfig map_datum;   ///< a map in another datum: convert or refuse
  ServiceConfig service;
};

/// The robot's and site's part: footprint, R_min, datum, field file.
void apply_description(const description::Description& d, AppConfig& cfg);

/// The front door: robot.yaml + site.yaml, planner.yaml (empty: defaults), then "key=value"
/// overrides; unknown keys are errors. Throws common::ConfigError.
AppConfig load_planner_config(const description::ConfigFiles& files,
                              const std::vector<std::string>& overrides);
/// planner.yaml with the built-in robot and site.
AppConfig load_app_config(const std::string& path);
/// The same from text (`source_name` stands for the file name in errors).
AppConfig parse_app_config(const std::string& text, const std::string& source_name);

/// Parses "x,y,yaw" (metres, metres, radians); throws std::invalid_argument naming `what`.
Pose2 parse_pose(const std::string& text, const std::string& what);

}  // namespace orchard::planner::app
