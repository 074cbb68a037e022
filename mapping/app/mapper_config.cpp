#include "mapping/app/mapper_config.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "common/config.hpp"

namespace orchard::mapping::app {
namespace {

using common::ConfigReader;
constexpr double kDeg = std::numbers::pi / 180.0;

void read_sensor(const ConfigReader& r, SensorChoice& s) {
  r.read("sensor.model", s.model);
  if (s.model != "os1-64" && s.model != "kitti-hdl64e" && s.model != "uniform") {
    r.fail("sensor.model", "expected os1-64, kitti-hdl64e or uniform, got '" + s.model + "'");
  }
  r.read("sensor.columns", s.columns, 16, 8192);
  r.read("sensor.beams", s.beams, 2, 256);
  r.read("sensor.fov_up_deg", s.fov_up_deg, -90.0, 90.0);
  r.read("sensor.fov_down_deg", s.fov_down_deg, -90.0, 90.0);
  r.read("sensor.min_range_m", s.min_range_m, 0.0, 1000.0);
  r.read("sensor.max_range_m", s.max_range_m, 0.1, 1000.0);
  if (s.fov_down_deg >= s.fov_up_deg) r.fail("sensor.fov_down_deg", "must be below fov_up_deg");
  if (s.min_range_m >= s.max_range_m) r.fail("sensor.min_range_m", "must be below max_range_m");
}

void read_slam(const ConfigReader& r, SlamConfig& c) {
  // T_base_lidar and the antenna lever arm are the robot's (robot.yaml frames).
  r.read("slam.deskew", c.deskew);
  r.read("slam.enable_loop_closure", c.enable_loop_closure);
  std::string mode = c.loop.mode == LoopMode::kPlain ? "plain" : "improved";
  r.read("slam.loop.mode", mode);
  if (mode != "plain" && mode != "improved") r.fail("slam.loop.mode", "expected plain or improved");
  c.loop.mode = mode == "plain" ? LoopMode::kPlain : LoopMode::kImproved;
  r.read("slam.loop.search_radius_m", c.loop.search_radius_m, 0.1, 1000.0);
  r.read("slam.loop.min_time_gap_s", c.loop.min_time_gap_s, 0.0, 1e6);
  r.read("slam.loop.min_similarity", c.loop.min_similarity, -1.0, 1.0);
  r.read("slam.loop.max_fitness_m2", c.loop.max_fitness_m2, 0.0, 100.0);
  r.read("slam.loop.min_inlier_ratio", c.loop.min_inlier_ratio, 0.0, 1.0);
  r.read("slam.mapping.enable_scan_to_map", c.mapping.enable_scan_to_map);
  r.read("slam.mapping.local_map_keyframes", c.mapping.local_map_keyframes, 1, 1000);
  r.read("slam.mapping.keyframe_distance_m", c.mapping.keyframe_distance_m, 0.0, 100.0);
  r.read("slam.mapping.keyframe_angle_rad", c.mapping.keyframe_angle_rad, 0.0, 3.2);
  r.read("slam.mapping.keyframe_voxel_m", c.mapping.keyframe_voxel_m, 0.0, 10.0);
  r.read("slam.mapping.local_map_voxel_m", c.mapping.local_map_voxel_m, 0.0, 10.0);
  r.read("slam.segmentation.min_cluster_points", c.segmentation.min_cluster_points, 1, 100000);
  r.read("slam.segmentation.sensor_mount_angle_rad", c.segmentation.sensor_mount_angle_rad,
         -1.6, 1.6);
  r.read("slam.features.edge_threshold", c.features.edge_threshold, 0.0, 10.0);
  r.read("slam.features.planar_threshold", c.features.planar_threshold, 0.0, 10.0);
  r.read("slam.graph.odom_sigma_translation_m", c.graph.odom_sigma_translation_m, 1e-6, 100.0);
  r.read("slam.graph.odom_sigma_rotation_rad", c.graph.odom_sigma_rotation_rad, 1e-7, 10.0);
  r.read("slam.gnss_max_time_offset_s", c.gnss_max_time_offset_s, 0.0, 10.0);
  r.read("slam.gnss_min_quality", c.gnss_min_quality, 0, 9);
  r.read("slam.gnss_seed.enabled", c.gnss_seed.enabled);
  r.read("slam.gnss_seed.max_time_offset_s", c.gnss_seed.max_time_offset_s, 0.0, 10.0);
  r.read("slam.gnss_seed.min_quality", c.gnss_seed.min_quality, 0, 9);
  r.read("slam.ground_tilt.enabled", c.ground_tilt.enabled);
  r.read("slam.ground_tilt.max_range_m", c.ground_tilt.max_range_m, 1.0, 200.0);
  r.read("slam.ground_tilt.sigma_rad", c.ground_tilt.sigma_rad, 1e-5, 1.0);
  r.read("slam.backend.threaded", c.backend.threaded);
  r.read("slam.backend.apply_after_frames", c.backend.apply_after_frames, 1, 100);
  r.read("slam.backend.max_outstanding_keyframes", c.backend.max_outstanding_keyframes, 1, 1000);
  r.read("slam.backend.thread_nice", c.backend.thread_nice, 0, 19);
  r.read("slam.backend.optimise_min_correction_m", c.backend.optimise_min_correction_m, 0.0, 100.0);
  r.read("slam.backend.optimise_min_correction_rad", c.backend.optimise_min_correction_rad, 0.0,
         3.2);
  r.read("slam.backend.max_deferred_loops", c.backend.max_deferred_loops, 0, 100000);
}

void read_grid(const ConfigReader& r, grid::GridConfig& g) {
  r.read("grid.resolution_m", g.resolution_m, 0.01, 10.0);
  r.read("grid.obstacle_min_height_m", g.obstacle_min_height_m, -10.0, 10.0);
  r.read("grid.obstacle_max_height_m", g.obstacle_max_height_m, -10.0, 50.0);
  r.read("grid.ground_cell_m", g.ground_cell_m, 0.05, 50.0);
  r.read("grid.ground_search_radius_m", g.ground_search_radius_m, 0.0, 50.0);
  r.read("grid.ground_max_slope", g.ground_max_slope, 0.0, 5.0);
  r.read("grid.sensor_height_m", g.sensor_height_m, -10.0, 10.0);
  r.read("grid.max_ray_range_m", g.max_ray_range_m, 0.5, 500.0);
  r.read("grid.min_ray_range_m", g.min_ray_range_m, 0.0, 50.0);
  r.read("grid.ray_bins", g.ray_bins, 8, 100000);
  r.read("grid.occupied_threshold", g.occupied_threshold, 0.0, 1.0);
  r.read("grid.free_threshold", g.free_threshold, 0.0, 1.0);
  r.read("grid.margin_m", g.margin_m, 0.0, 100.0);
  r.read("grid.ground_seed_slope", g.ground_seed_slope, 0.0, 5.0);
  r.read("grid.ground_percentile", g.ground_percentile, 0.0, 1.0);
  r.read("grid.fill_enclosed_m", g.fill_enclosed_m, 0.0, 10.0);
  r.read("grid.occupied_evidence_weight", g.occupied_evidence_weight, 1.0, 100.0);
  r.read("grid.obstacle_dilation_m", g.obstacle_dilation_m, 0.0, 1.0);
  r.read("grid.ground_step_slope", g.ground_step_slope, 0.0, 10.0);
  r.read("grid.ground_unseen_slope", g.ground_unseen_slope, 0.0, 10.0);
  r.read("grid.occlusion_fill_m", g.occlusion_fill_m, 0.0, 5.0);
  r.read("grid.occlusion_min_width_m", g.occlusion_min_width_m, 0.0, 10.0);
  try {
    g.validate();
  } catch (const std::invalid_argument& e) {
    r.fail("grid", e.what());
  }
}

}  // namespace

SensorModel make_sensor_model(const SensorChoice& c, const std::vector<double>& meta_alt_deg) {
  SensorModel m;
  if (!meta_alt_deg.empty()) {
    m.columns = c.columns;
    for (double a : meta_alt_deg) m.beam_altitudes_rad.push_back(a * kDeg);
  } else if (c.model == "kitti-hdl64e") {
    m = SensorModel::kitti_hdl64e();
  } else if (c.model == "uniform") {
    m = SensorModel::uniform(c.beams, c.fov_up_deg * kDeg, c.fov_down_deg * kDeg, c.columns);
  } else {
    m = SensorModel::os1_64(c.columns);
  }
  if (c.model != "kitti-hdl64e" || !meta_alt_deg.empty()) {
    m.min_range_m = c.min_range_m;
    m.max_range_m = c.max_range_m;
  }
  m.validate();
  return m;
}

SlamConfig mapper_slam_defaults() {
  SlamConfig s;
  s.loop.max_fitness_m2 = 0.3;
  s.loop.min_inlier_ratio = 0.3;
  // Sized for the paper plot under the per-voxel cap (config/mapper.yaml says how).
  s.backend.keyframe_memory_budget_mb = 192.0;
  return s;
}

void apply_description(const description::Description& d, MapperConfig& c) {
  c.slam.T_base_lidar = d.robot.T_base_lidar.isometry();
  c.slam.antenna_base_m = d.robot.primary_antenna_base_m;
  c.slam.heading_offset_rad = d.robot.heading_offset_rad();
  c.datum = d.site.datum;
}

static void read_mapper(const ConfigReader& r, MapperConfig& c) {
  read_sensor(r, c.sensor);
  read_slam(r, c.slam);
  read_grid(r, c.grid);
  r.read("input.ouster.lidar_port", c.ouster.lidar_port, 0, 65535);
  r.read("input.ouster.min_column_fraction", c.ouster.min_column_fraction, 0.0, 1.0);
  r.read("input.kitti.frame_period_s", c.kitti.frame_period_s, 1e-3, 10.0);
  r.read("output.map_voxel_m", c.map_voxel_m, 0.0, 10.0);
  r.read("use_gnss", c.use_gnss);
  r.read("memory.keyframe_store_mb", c.slam.backend.keyframe_memory_budget_mb, 0.0, 1e6);
  r.read("memory.grid_scans_mb", c.grid_scans_budget_mb, 0.0, 1e6);
  r.read("memory.grid_scans_voxel_m", c.grid_scans_voxel_m, 0.005, 1.0);
  r.read("memory.max_points_per_voxel", c.slam.backend.store_cap.max_points_per_voxel, 0, 60000);
  r.read("memory.point_cap_voxel_m", c.slam.backend.store_cap.voxel_m, 0.01, 100.0);
  r.read("online.lcm_url", c.online.lcm_url);
  r.read("online.grid_period_s", c.online.grid_period_s, 0.1, 3600.0);
  r.read("online.status_period_s", c.online.status_period_s, 0.05, 3600.0);
  r.read("online.max_queue", c.online.max_queue, 1, 1000);
  // The tilt factors need RTK-pinned neighbours: without GNSS no keyframe samples its ground.
  if (!c.use_gnss) c.slam.ground_tilt.enabled = false;
}

MapperConfig load_mapper_config(const description::ConfigFiles& files,
                                const std::vector<std::string>& overrides) {
  MapperConfig c;
  c.source = files.config.empty() ? "defaults" : files.config;
  apply_description(description::load_description(files.description, overrides), c);
  description::read_file_and_overrides(files.config,
                                       description::split_overrides(overrides).own, c, read_mapper);
  c.slam.sensor = make_sensor_model(c.sensor);
  try {
    c.slam.validate();
    c.grid.validate();
  } catch (const std::invalid_argument& e) {
    throw common::ConfigError(c.source + ": " + e.what());
  }
  return c;
}

MapperConfig load_mapper_config(const std::string& path) { return load_mapper_config(description::ConfigFiles{path, {}}); }

MapperConfig default_mapper_config() { return load_mapper_config(description::ConfigFiles{}); }

}  // namespace orchard::mapping::app
