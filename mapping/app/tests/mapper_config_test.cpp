#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <thread>
#include <vector>

#include "common/config.hpp"
#include "mapping/app/frame_convert.hpp"
#include "mapping/app/mapper_config.hpp"
#include "mapping/app/progress.hpp"
#include "tests/support/shipped_config.hpp"
#include "tests/support/test_dir.hpp"

namespace orchard::mapping::app {
namespace {

namespace fs = std::filesystem;

std::string write_yaml(const test_support::TestDir& dir, const std::string& name,
                       const std::string& text) {
  const fs::path p = dir / (name + ".yaml");
  std::ofstream(p) << text;
  return p.string();
}

TEST(MapperConfig, ShippedConfigLoads) {
  const MapperConfig c = load_mapper_config(std::string(ORCHARD_SOURCE_DIR) + "/config/mapper.yaml");
  EXPECT_DOUBLE_EQ(c.grid.obstacle_min_height_m, 0.3);
  EXPECT_DOUBLE_EQ(c.grid.obstacle_max_height_m, 1.8);
  EXPECT_DOUBLE_EQ(c.grid.resolution_m, 0.1);
  EXPECT_EQ(c.slam.sensor.beam_altitudes_rad.size(), 64u);
  EXPECT_NEAR(c.slam.T_base_lidar.translation().z(), 1.0, 1e-12);
}

/// Built-in defaults equal the shipped files: every field, loaded with no file and with the
/// shipped mapper.yaml + robot.yaml + site.yaml. (The lever arm was once zero built in while
/// mapper.yaml said (-0.5, 0, 0.8): a 0.95 m trajectory error without --config.)
TEST(MapperConfig, DefaultsEqualShippedFiles) {
  const MapperConfig a = default_mapper_config();
  const MapperConfig b = load_mapper_config(test_support::shipped_config("mapper.yaml"));
#define SAME(field) EXPECT_EQ(a.field, b.field) << #field
  SAME(sensor.model); SAME(sensor.columns); SAME(sensor.beams); SAME(sensor.fov_up_deg);
  SAME(sensor.fov_down_deg); SAME(sensor.min_range_m); SAME(sensor.max_range_m);
  EXPECT_TRUE(a.slam.T_base_lidar.isApprox(b.slam.T_base_lidar, 0.0));
  SAME(slam.antenna_base_m); SAME(slam.deskew); SAME(slam.enable_loop_closure);
  SAME(slam.loop.mode); SAME(slam.loop.search_radius_m); SAME(slam.loop.min_time_gap_s);
  SAME(slam.loop.min_similarity); SAME(slam.loop.max_fitness_m2); SAME(slam.loop.min_inlier_ratio);
  SAME(slam.mapping.enable_scan_to_map); SAME(slam.mapping.local_map_keyframes);
  SAME(slam.mapping.keyframe_distance_m); SAME(slam.mapping.keyframe_angle_rad);
  SAME(slam.mapping.keyframe_voxel_m); SAME(slam.mapping.local_map_voxel_m);
  SAME(slam.segmentation.min_cluster_points); SAME(slam.segmentation.sensor_mount_angle_rad);
  SAME(slam.features.edge_threshold); SAME(slam.features.planar_threshold);
  SAME(slam.graph.odom_sigma_translation_m); SAME(slam.graph.odom_sigma_rotation_rad);
  SAME(slam.gnss_max_time_offset_s); SAME(slam.gnss_min_quality); SAME(slam.heading_offset_rad);
  SAME(slam.gnss_seed.enabled); SAME(slam.gnss_seed.max_time_offset_s);
  SAME(slam.gnss_seed.min_quality); SAME(slam.ground_tilt.enabled);
  SAME(slam.ground_tilt.max_range_m); SAME(slam.ground_tilt.sigma_rad);
  SAME(slam.sensor.beam_altitudes_rad); SAME(slam.sensor.columns);
  SAME(grid.resolution_m); SAME(grid.obstacle_min_height_m); SAME(grid.obstacle_max_height_m);
  SAME(grid.ground_cell_m); SAME(grid.ground_search_radius_m); SAME(grid.ground_max_slope);
  SAME(grid.sensor_height_m); SAME(grid.max_ray_range_m); SAME(grid.min_ray_range_m);
  SAME(grid.ray_bins); SAME(grid.occupied_threshold); SAME(grid.free_threshold); SAME(grid.margin_m);
  SAME(grid.ground_step_slope); SAME(grid.ground_unseen_slope); SAME(grid.occupied_evidence_weight);
  SAME(grid.fill_enclosed_m); SAME(grid.occlusion_fill_m); SAME(grid.occlusion_min_width_m);
  SAME(ouster.lidar_port); SAME(ouster.min_column_fraction); SAME(kitti.frame_period_s);
  SAME(online.lcm_url); SAME(online.grid_period_s); SAME(online.status_period_s);
  SAME(online.max_queue); SAME(use_gnss); SAME(map_voxel_m);
  SAME(slam.backend.keyframe_memory_budget_mb); SAME(grid_scans_budget_mb);
  SAME(grid_scans_voxel_m);
  SAME(slam.backend.store_cap.max_points_per_voxel); SAME(slam.backend.store_cap.voxel_m);
  SAME(slam.backend.threaded); SAME(slam.backend.apply_after_frames);
  SAME(slam.backend.max_outstanding_keyframes); SAME(slam.backend.thread_nice);
  SAME(slam.backend.optimise_min_correction_m); SAME(slam.backend.optimise_min_correction_rad);
  SAME(slam.backend.max_deferred_loops);
  SAME(datum.latitude_deg); SAME(datum.longitude_deg); SAME(datum.height_m);
#undef SAME
  EXPECT_GT(a.slam.backend.keyframe_memory_budget_mb, 0.0);  // bounded by default
  EXPECT_GT(a.grid_scans_budget_mb, 0.0);
  EXPECT_GT(a.slam.backend.store_cap.max_points_per_voxel, 0);
  EXPECT_EQ(a.slam.antenna_base_m, Eigen::Vector3d(-0.5, 0.0, 0.8));  // not zero
  const MapperConfig set = load_mapper_config(description::ConfigFiles{}, {"robot.frames.primary_antenna_base_m=[0.1, 0.2, 1.5]",
                                                   "grid.resolution_m=0.05"});
  EXPECT_EQ(set.slam.antenna_base_m, Eigen::Vector3d(0.1, 0.2, 1.5));
  EXPECT_DOUBLE_EQ(set.grid.resolution_m, 0.05);
  // Without GNSS nothing pins the neighbours the tilt is measured against: no ground sampled.
  EXPECT_TRUE(set.slam.ground_tilt.enabled);
  EXPECT_FALSE(load_mapper_config(description::ConfigFiles{}, {"use_gnss=false"}).slam.ground_tilt.enabled);
}

// A bad mapper.yaml is a ConfigError naming the file and what the case lists.
TEST(MapperConfig, ErrorsNameFileLineAndKey) {
  const test_support::TestDir test_dir;
  struct Case {
    std::string name, yaml;
    std::vector<std::string> said;
  };
  const Case cases[] = {
      {"bad", "grid:\n  resolution_m: -1\n", {":2", "grid.resolution_m"}},
      {"typo", "grid:\n  resolutoin_m: 0.2\n", {"resolutoin_m"}},
      // The robot's keys now live in robot.yaml: a mapper.yaml still carrying them says so.
      {"old", "slam:\n  antenna_base_m: [-0.5, 0, 0.8]\n", {"moved to robot.yaml"}},
  };
  for (const Case& c : cases) {
    const std::string path = write_yaml(test_dir, c.name, c.yaml);
    try {
      load_mapper_config(path);
      ADD_FAILURE() << c.name << ": loaded";
    } catch (const common::ConfigError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find(path), std::string::npos) << m;
      for (const std::string& s : c.said) EXPECT_NE(m.find(s), std::string::npos) << c.name << ": " << m;
    }
  }
  const std::string model = write_yaml(test_dir, "model", "sensor:\n  model: velodyne\n");
  EXPECT_THROW(load_mapper_config(model), common::ConfigError);
  const std::string band = write_yaml(test_dir, "band", "grid:\n  obstacle_min_height_m: 2.0\n");
  EXPECT_THROW(load_mapper_config(band), common::ConfigError);
  const std::string seed =
      write_yaml(test_dir, "seed", "slam:\n  gnss_seed:\n    max_time_offset_s: 11\n");
  try {
    load_mapper_config(seed);
    FAIL();
  } catch (const common::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("slam.gnss_seed.max_time_offset_s"), std::string::npos)
        << e.what();
  }
}

TEST(MapperConfig, SensorFromMetadataAltitudes) {
  SensorChoice c;
  const SensorModel m = make_sensor_model(c, {10.0, 0.0, -10.0});
  ASSERT_EQ(m.beam_altitudes_rad.size(), 3u);
  EXPECT_NEAR(m.beam_altitudes_rad[0], 10.0 * M_PI / 180.0, 1e-12);
}

TEST(FrameConvert, PercentileAndRings) {
  EXPECT_DOUBLE_EQ(percentile({}, 0.5), 0.0);
  EXPECT_DOUBLE_EQ(percentile({3, 1, 2}, 0.5), 2.0);
  EXPECT_DOUBLE_EQ(percentile({0, 10}, 0.99), 9.9);
  io::LidarFrame f;
  f.utime_us = 1500000;
  f.points_m = {{1, 0, 0}, {2, 0, 0}};
  f.ring = {0, 70};  // 70 is not a beam of a 64-beam model: rings dropped
  const Scan s = to_core(f, 64);
  EXPECT_DOUBLE_EQ(s.stamp_s, 1.5);
  EXPECT_TRUE(s.ring.empty());
  f.ring = {0, 63};
  EXPECT_EQ(to_core(f, 64).ring.size(), 2u);
}

TEST(Progress, RendersRateAndEta) {
  const std::string s = ProgressBar::render(0.25, 50, 10.0, "");
  EXPECT_NE(s.find("25.0%"), std::string::npos) << s;
  EXPECT_NE(s.find("5.0 frames/s"), std::string::npos) << s;
  EXPECT_NE(s.find("ETA 00:30"), std::string::npos) << s;
}

// Off a terminal: whole lines (a log file keeps them), no carriage return or escape codes,
// at most one per period, and a last line at the end.
TEST(Progress, OffATerminalWritesPlainLinesAtMostOncePerPeriod) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  const auto t0 = std::chrono::steady_clock::now();
  {
    ProgressBar lines(true, f, 0.05);
    for (int i = 1; i <= 30; ++i) {
      lines.update(i / 40.0, i);
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    lines.finish(40);
  }
  const double elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::rewind(f);
  std::string text;
  for (int c = std::fgetc(f); c != EOF; c = std::fgetc(f)) text.push_back(static_cast<char>(c));
  std::fclose(f);
  EXPECT_EQ(text.find('\r'), std::string::npos) << text;
  EXPECT_EQ(text.find('\x1b'), std::string::npos) << text;
  const auto n = std::count(text.begin(), text.end(), '\n');
  // Updates over >= 300 ms with a 50 ms period: at most one line per period elapsed (however
  // slow the machine) plus the last; at least the last and one on the way.
  EXPECT_GE(n, 2) << text;
  EXPECT_LE(static_cast<double>(n), elapsed_s / 0.05 + 1.0) << text << elapsed_s;
  EXPECT_EQ(text.back(), '\n');
  EXPECT_NE(text.rfind("progress: [##############################] 100.0% 40 frames"), std::string::npos) << text;
}

}  // namespace
}  // namespace orchard::mapping::app
