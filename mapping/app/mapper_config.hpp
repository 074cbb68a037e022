#pragma once
/// orchard-mapper's configuration (config/mapper.yaml): the SLAM pipeline, the grid, the inputs
/// and the online mode. Every field defaults to the struct's own value.

#include <string>
#include <vector>

#include "mapping/core/slam_pipeline.hpp"
#include "mapping/grid/navigation_grid.hpp"
#include "mapping/io/kitti_source.hpp"
#include "mapping/io/ouster_pcap_source.hpp"

namespace orchard::mapping::app {

struct OnlineConfig {
  std::string lcm_url = "udpm://239.255.76.67:7667?ttl=0";
  double grid_period_s = 5.0;     ///< GRID_MAP publication period [s]
  double status_period_s = 1.0;   ///< MAPPER_STATUS period [s]
  int max_queue = 4;              ///< frames waiting; older ones are dropped and counted
};

/// Which beam model the range image uses.
struct SensorChoice {
  std::string model = "os1-64";   ///< os1-64 | kitti-hdl64e | uniform; --meta overrides
  int columns = 1024;             ///< range image columns
  int beams = 64;                 ///< uniform: beams
  double fov_up_deg = 16.6;       ///< uniform: top beam [deg]
  double fov_down_deg = -16.6;    ///< uniform: bottom beam [deg]
  double min_range_m = 0.5;       ///< [m]
  double max_range_m = 120.0;     ///< [m]
};

struct MapperConfig {
  SensorChoice sensor;
  SlamConfig slam;
  grid::GridConfig grid;
  io::OusterPcapConfig ouster;
  io::KittiConfig kitti;
  OnlineConfig online;
  bool use_gnss = true;           ///< RTK position factors from GNSS_FIX
  double map_voxel_m = 0.1;       ///< global map PCD voxel filter [m]
  std::string source;             ///< the file it came from ("defaults" when none)
};

/// Reads a mapper YAML (absent keys keep their defaults) and validates it; throws
/// common::ConfigError naming the file, line and key, also for keys it does not know.
MapperConfig load_mapper_config(const std::string& path);
/// The defaults, validated (no file).
MapperConfig default_mapper_config();
/// The sensor model for a choice, or from Ouster metadata beam altitudes when given [deg].
SensorModel make_sensor_model(const SensorChoice& choice,
                              const std::vector<double>& metadata_altitudes_deg = {});

}  // namespace orchard::mapping::app
