#include "tools/vineyard/generator_config.hpp"

#include <filesystem>

#include "common/config.hpp"

namespace orchard::vineyard {
namespace {

using common::ConfigReader;

void read_world(const ConfigReader& r, WorldConfig& w) {
  r.read("seed", w.seed);  // the datum: site.yaml
  FieldConfig& f = w.field;
  const ConfigReader s = r.section("field");
  s.read("width_m", f.width_m, 3.0, 2000.0);
  s.read("length_m", f.length_m, 10.0, 2000.0);
  s.read("row_spacing_m", f.row_spacing_m, 1.0, 20.0);
  s.read("headland_m", f.headland_m, 0.0, 100.0);
  s.read("post_spacing_m", f.post_spacing_m, 1.0, 50.0);
  s.read("post_radius_m", f.post_radius_m, 0.01, 0.5);
  s.read("post_height_m", f.post_height_m, 0.5, 5.0);
  s.read_list("wire_heights_m", f.wire_heights_m);
  s.read("wire_radius_m", f.wire_radius_m, 0.001, 0.1);
  s.read("trunk_spacing_m", f.trunk_spacing_m, 0.2, 10.0);
  s.read("trunk_radius_m", f.trunk_radius_m, 0.01, 0.5);
  s.read("trunk_height_m", f.trunk_height_m, 0.1, 3.0);
  s.read("canopy_bottom_m", f.canopy_bottom_m, 0.0, 5.0);
  s.read("canopy_top_m", f.canopy_top_m, 0.1, 6.0);
  s.read("canopy_width_m", f.canopy_width_m, 0.05, 5.0);
  s.read("foliage_clusters_per_m", f.foliage_clusters_per_m, 0.0, 100.0);
  s.read("gap_probability", f.gap_probability, 0.0, 1.0);
  s.read("grass_tufts_per_100m2", f.grass_tufts_per_100m2, 0.0, 1000.0);
  s.read("bins", f.bins, 0, 1000);
  s.read("tractor", f.tractor);
  s.read("building", f.building);
  s.read("tree_line", f.tree_line);
  s.read("boundary_margin_m", f.boundary_margin_m, 5.0, 500.0);
  const ConfigReader g = r.section("ground");
  g.read("slope_east", w.ground.slope_east, -0.3, 0.3);
  g.read("slope_north", w.ground.slope_north, -0.3, 0.3);
  g.read("roughness_m", w.ground.roughness_m, 0.0, 1.0);
  g.read("roughness_wavelength_m", w.ground.roughness_wavelength_m, 1.0, 1000.0);
  g.read("cell_m", w.ground.cell_m, 0.05, 5.0);
}

void read_lidar(const ConfigReader& r, const std::string& config_dir, GeneratorConfig& c) {
  const ConfigReader s = r.section("lidar");
  std::string meta;
  s.read("metadata", meta);
  if (meta == "nominal") {
    c.lidar_metadata_path = meta;
  } else if (!meta.empty()) {
    const std::filesystem::path p(meta);
    c.lidar_metadata_path = p.is_absolute() ? meta : (config_dir / p).lexically_normal().string();
  }
  LidarConfig& l = c.lidar;
  s.read("range_noise_sigma_m", l.range_noise_sigma_m, 0.0, 1.0);
  s.read("max_range_m", l.max_range_m, 1.0, 500.0);
  s.read("min_range_m", l.min_range_m, 0.0, 10.0);
  s.read("dropout_probability", l.dropout_probability, 0.0, 1.0);
  s.read("intensity_noise", l.intensity_noise, 0.0, 1.0);
  // the mount (T_base_lidar): robot.yaml
  s.read("seed", l.seed);
  s.read("threads", l.threads, 1, 256);
  s.read("record_rate_hz", l.record_rate_hz, 0.0, 1000.0);
  s.read("scene.low_cell_m", c.scene.low_cell_m, 0.1f, 20.0f);
  s.read("scene.tall_cell_m", c.scene.tall_cell_m, 0.1f, 50.0f);
}

void read_drive(const ConfigReader& r, DriveConfig& d) {
  const ConfigReader s = r.section("drive");
  std::string route = to_string(d.route);
  s.read("route", route);
  try {
    d.route = route_kind_from_string(route);
  } catch (const std::invalid_argument& e) {
    s.fail("route", e.what());
  }
  s.read("first_lane", d.first_lane, -1, 10000);
  s.read("lanes_apart", d.lanes_apart, 1, 100);
  s.read("coverage_lane_step", d.coverage_lane_step, 1, 10);
  s.read("loop_overlap_m", d.loop_overlap_m, 0.0, 1000.0);
  s.read("approach_m", d.approach_m, 0.1, 100.0);
  s.read("speed_mps", d.speed_mps, 0.05, 5.0);
  s.read("accel_mps2", d.accel_mps2, 0.01, 10.0);
  s.read("rate_hz", d.rate_hz, 10.0, 1000.0);
  s.read("max_duration_s", d.max_duration_s, 0.0, 1e6);
  s.read("vehicle", d.vehicle);
  if (d.vehicle != "plant" && d.vehicle != "kinematic") {
    s.fail("vehicle", "expected 'plant' or 'kinematic', got '" + d.vehicle + "'");
  }
  s.read("surface", d.surface);
  s.read("lookahead_m", d.lookahead_m, 0.2, 10.0);
  s.read("plant_seed", d.plant_seed);
}

void read_rest(const ConfigReader& r, GeneratorConfig& c) {
  const ConfigReader g = r.section("gnss");
  g.read("rate_hz", c.gnss.rate_hz, 0.1, 100.0);
  g.read("sigma_horizontal_m", c.gnss.sigma_horizontal_m, 0.0, 10.0);
  g.read("sigma_up_m", c.gnss.sigma_up_m, 0.0, 10.0);
  g.read("correlation_time_s", c.gnss.correlation_time_s, 0.01, 1e4);
  g.read("heading_sigma_deg", c.gnss.heading_sigma_deg, 0.0, 10.0);
  // the antennas: robot.yaml
  g.read("seed", c.gnss.seed);
  const ConfigReader m = r.section("grid");
  m.read("resolution_m", c.grid.resolution_m, 0.01, 5.0);
  m.read("margin_m", c.grid.margin_m, 0.0, 100.0);
  m.read("band_low_m", c.grid.band_low_m, -1.0, 5.0);
  m.read("band_high_m", c.grid.band_high_m, 0.0, 10.0);
  const ConfigReader o = r.section("output");
  o.read("kitti", c.output.kitti);
  o.read("lcm_log", c.output.lcm_log);
  o.read("lcm_organised", c.output.lcm_organised);
  o.read("truth_rate_hz", c.output.truth_rate_hz, 1.0, 1000.0);
  o.read("start_utime", c.output.start_utime);
}

}  // namespace

void apply_description(const description::Description& d, GeneratorConfig& c) {
  c.world.datum = d.site.datum;
  c.lidar.mount_xyz_m = d.robot.T_base_lidar.xyz_m;
  c.lidar.mount_rpy_rad = d.robot.T_base_lidar.rpy_rad;
  c.gnss.primary_antenna_m = d.robot.primary_antenna_base_m;
  c.gnss.secondary_antenna_m = d.robot.secondary_antenna_base_m;
}

GeneratorConfig load_vineyard_config(const description::ConfigFiles& files,
                                     const std::vector<std::string>& overrides,
                                     const std::string& default_metadata_path) {
  GeneratorConfig c;
  c.lidar_metadata_path = default_metadata_path;
  // Relative metadata paths resolve against the config file's folder (--set: the cwd).
  std::string dir = std::filesystem::current_path().string();
  if (!files.config.empty()) dir = std::filesystem::absolute(files.config).parent_path().string();
  description::load_config_files(
      files, overrides, c, apply_description,
      [&dir](const ConfigReader& r, GeneratorConfig& g) {
        read_world(r.section("world"), g.world);
        read_lidar(r, dir, g);
        read_drive(r, g.drive);
        read_rest(r, g);
      });
  return c;
}

GeneratorConfig default_generator_config(const std::string& default_metadata_path) {
  return load_vineyard_config({}, {}, default_metadata_path);
}

GeneratorConfig load_generator_config(const std::string& path,
                                      const std::string& default_metadata_path) {
  return load_vineyard_config({path, {}}, {}, default_metadata_path);
}

void apply_small_world(GeneratorConfig& c) {
  FieldConfig& f = c.world.field;
  f.width_m = 8 * f.row_spacing_m;
  f.length_m = 42.0;
  f.headland_m = 6.0;
  f.bins = 2;
  f.boundary_margin_m = 15.0;
  c.grid.margin_m = std::min(c.grid.margin_m, 5.0);
  c.drive.route = RouteKind::kInspectionLoop;
  c.drive.first_lane = 2;
  c.drive.lanes_apart = 2;
  c.drive.loop_overlap_m = 6.0;
}

}  // namespace orchard::vineyard
