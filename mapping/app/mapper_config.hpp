#pragma once
/// orchard-mapper's configuration: its own tuning (config/mapper.yaml: the SLAM pipeline, the
/// grid, the inputs, the online mode), the robot's LiDAR mount and antenna (robot.yaml) and the
/// site's datum (site.yaml). Every field defaults to the struct's own value.

#include <string>
#include <vector>

#include "common/geodesy.hpp"
#include "description/description.hpp"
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

/// The mapper's SLAM defaults: the core's, with the loop acceptance measured on the vineyard
/// (the values config/mapper.yaml ships; the core's 0.05 m^2 / 0.5 are stricter), and a
/// keyframe-store budget sized for the paper plot (the core's 0 is unbounded).
SlamConfig mapper_slam_defaults();

struct MapperConfig {
  SensorChoice sensor;
  SlamConfig slam = mapper_slam_defaults();
  grid::GridConfig grid;
  io::OusterPcapConfig ouster;
  io::KittiConfig kitti;
  OnlineConfig online;
  bool use_gnss = true;           ///< RTK position factors from GNSS_FIX
  double map_voxel_m = 0.1;       ///< global map PCD voxel filter [m]
  /// The keyframes' full scans held for the grid [MB] (0: unbounded): over it, every held scan
  /// is re-voxelised at twice the voxel side, and the run says so. Sized for the paper plot.
  double grid_scans_budget_mb = 512.0;
  /// Their first voxel side [m]. Coarser voxels lose sparse foliage: on the small worlds with
  /// RTK, obstacle IoU 0.810 at 0.03 m against 0.777 at 0.05 m (0.813 from the raw sweeps).
  double grid_scans_voxel_m = 0.03;
  common::Datum datum;            ///< site.yaml datum: the map frame the outputs name
  std::string source;             ///< the file it came from ("defaults" when none)
};

/// The robot's and site's part: T_base_lidar, the primary antenna lever arm, the datum.
void apply_description(const description::Description& d, MapperConfig& cfg);

/// The front door: robot.yaml + site.yaml, the mapper's own YAML (empty: defaults), then
/// "key=value" overrides (robot./site. keys to the descriptions); validates; throws
/// common::ConfigError naming the file, line and key, also for keys it does not know.
MapperConfig load_mapper_config(const description::ConfigFiles& files,
                                const std::vector<std::string>& overrides = {});
/// load_mapper_config({path, {}}): the mapper's YAML with the built-in robot and site.
MapperConfig load_mapper_config(const std::string& path);
/// The defaults, validated (no file): the built-in robot and site (= the shipped files).
MapperConfig default_mapper_config();
/// The sensor model for a choice, or from Ouster metadata beam altitudes when given [deg].
SensorModel make_sensor_model(const SensorChoice& choice,
                              const std::vector<double>& metadata_altitudes_deg = {});

}  // namespace orchard::mapping::app
