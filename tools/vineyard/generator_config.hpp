#pragma once
/// Everything the generator needs, read from config/vineyard.yaml (ConfigReader: errors name
/// the file, line and key; absent keys keep the defaults, which are the paper's plot), with the
/// robot's LiDAR mount and antennas from robot.yaml and the datum from site.yaml.

#include <cstdint>
#include <string>
#include <vector>

#include "description/description.hpp"
#include "tools/vineyard/drive.hpp"
#include "tools/vineyard/gnss.hpp"
#include "tools/vineyard/lidar.hpp"
#include "tools/vineyard/raycast.hpp"
#include "tools/vineyard/truth_grid.hpp"
#include "tools/vineyard/world.hpp"

namespace orchard::vineyard {

struct OutputConfig {
  bool kitti = true;               ///< KITTI-style sequence folder
  bool lcm_log = true;             ///< LCM event log
  bool lcm_organised = false;      ///< LIDAR_POINTS with every pixel (true) or returns only
  double truth_rate_hz = 50.0;     ///< SIM_TRUTH rate [Hz]
  int64_t start_utime = 1'783'000'000'000'000;  ///< time of t = 0 (UTC, microseconds)
};

struct GeneratorConfig {
  WorldConfig world;
  SceneConfig scene;
  LidarConfig lidar;
  std::string lidar_metadata_path;  ///< resolved path of the Ouster metadata JSON, or "nominal"
  DriveConfig drive;
  GnssConfig gnss;
  TruthGridConfig grid;
  OutputConfig output;
};

/// The robot's and site's part: datum, LiDAR mount, antennas.
void apply_description(const description::Description& d, GeneratorConfig& cfg);

/// The front door: robot.yaml + site.yaml, vineyard.yaml (empty: defaults), then "key=value"
/// overrides; unknown keys are errors. Relative metadata paths resolve against the file's
/// folder, an empty one falls back to `default_metadata_path`. Throws common::ConfigError.
GeneratorConfig load_vineyard_config(const description::ConfigFiles& files,
                                     const std::vector<std::string>& overrides,
                                     const std::string& default_metadata_path);
/// vineyard.yaml with the built-in robot and site.
GeneratorConfig load_generator_config(const std::string& path,
                                      const std::string& default_metadata_path);
/// The defaults (no file).
GeneratorConfig default_generator_config(const std::string& default_metadata_path);

/// Shrinks the world and the drive for quick end-to-end runs: 8 rows 30 m long, narrow
/// margins, the same kinds of objects; the inspection loop around two rows.
void apply_small_world(GeneratorConfig& config);

}  // namespace orchard::vineyard
