#include "tools/vineyard/generator.hpp"

#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>
#include <orchard/point_cloud_t.hpp>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "common/config.hpp"
#include "common/map_server_io.hpp"
#include "tools/vineyard/outputs.hpp"
#include "tests/support/shipped_config.hpp"
#include "tests/support/test_dir.hpp"
#include "tools/vineyard/tests/test_util.hpp"

namespace orchard::vineyard {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

class GeneratorTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!testing::have_metadata()) GTEST_SKIP() << "shared data absent";
    config_ = default_generator_config(testing::os1_64_metadata_path());
    apply_small_world(config_);
  }
  GenerateSummary run(const std::string& name) {
    GenerateOptions o;
    o.out_dir = (dir_ / name).string();
    o.max_scans = 6;
    return generate(config_, o);
  }
  GeneratorConfig config_;
  const orchard::test_support::TestDir test_dir_;  ///< this test's own folder (tests run in parallel)
  const fs::path dir_ = test_dir_.path();
};

TEST_F(GeneratorTest, WritesEveryOutputConsistently) {
  const GenerateSummary s = run("a");
  const fs::path out = dir_ / "a";
  EXPECT_FALSE(fs::exists(dir_ / "a.partial"));
  EXPECT_EQ(s.scans, 6);
  // KITTI: one bin per sweep, times and poses consistent with the drive.
  std::ifstream times(out / "kitti/times.txt"), poses(out / "kitti/poses.txt");
  const Trajectory traj = drive_route(build_world(config_.world),
                                      make_route(build_world(config_.world), config_.drive),
                                      config_.drive);
  const Eigen::Isometry3d T_bs =
      OusterLidar(common::read_ouster_metadata(config_.lidar_metadata_path), config_.lidar)
          .T_base_sensor();
  for (int i = 0; i < 6; ++i) {
    double t = 0;
    times >> t;
    EXPECT_NEAR(t, 0.1 * i, 1e-9);
    Eigen::Matrix<double, 3, 4> T;
    for (int k = 0; k < 12; ++k) poses >> T(k / 4, k % 4);
    const Eigen::Isometry3d expected = traj.T_map_base(t) * T_bs;
    EXPECT_TRUE(T.isApprox(expected.matrix().topRows<3>(), 1e-6));
    char name[32];
    std::snprintf(name, sizeof name, "%06d.bin", i);
    const auto pts = read_kitti_bin((out / "kitti/velodyne" / name).string());
    EXPECT_GT(pts.size() / 4, 20000u);
    EXPECT_EQ(fs::file_size(out / "kitti/point_info" / name), pts.size() / 4 * 12);
  }
  // LCM log: time-ordered, all three channels, organised clouds.
  lcm::LogFile log((out / "drive.lcmlog").string(), "r");
  ASSERT_TRUE(log.good());
  std::map<std::string, int> count;
  int64_t last = 0;
  while (const lcm::LogEvent* ev = log.readNextEvent()) {
    EXPECT_GE(ev->timestamp, last);
    last = ev->timestamp;
    ++count[ev->channel];
    if (ev->channel == "LIDAR_POINTS") {
      orchard::point_cloud_t m;
      ASSERT_GT(m.decode(ev->data, 0, ev->datalen), 0);
      EXPECT_GT(m.num_points, 20000);
      EXPECT_LT(m.num_points, 64 * 1024);
      EXPECT_EQ(m.rows, 64);
      EXPECT_EQ(m.cols, 0);
      for (int k = 0; k < m.num_points; k += 97) {
        EXPECT_GT(std::hypot(m.x[k], m.y[k], m.z[k]), 0.4);
        EXPECT_GE(m.ring[k], 0);
        EXPECT_LT(m.ring[k], 64);
        EXPECT_GE(m.time_offset_s[k], 0.0f);
        EXPECT_LT(m.time_offset_s[k], 0.1f);
      }
      EXPECT_TRUE(m.pose_valid);
    }
  }
  EXPECT_EQ(count["LIDAR_POINTS"], 6);
  EXPECT_EQ(count["GNSS_FIX"], 7);   // 10 Hz, t = 0 .. 0.6 s
  EXPECT_EQ(count["SIM_TRUTH"], 31); // 50 Hz
  // Field and grid.
  const YAML::Node field = YAML::LoadFile((out / "field.yaml").string());
  EXPECT_EQ(field["rows"].size(), 8u);
  EXPECT_DOUBLE_EQ(field["datum"]["latitude_deg"].as<double>(), 37.07420);
  EXPECT_DOUBLE_EQ(field["rows"][0]["points"][1]["y"].as<double>(), 42.0 - 6.0);
  EXPECT_DOUBLE_EQ(field["rows"][1]["points"][0]["x"].as<double>(), 4.5);
  EXPECT_EQ(field["rows"][1]["name"].as<std::string>(), "r1");
  EXPECT_EQ(field["frame"].as<std::string>(), "enu");
  const common::OccupancyGrid g = common::read_map_server((out / "grid/truth_grid.yaml").string());
  EXPECT_EQ(g.width, static_cast<int>(std::ceil((24.0 + 10.0) / 0.1)));
}

TEST_F(GeneratorTest, SameSeedSameBytes) {
  run("a");
  run("b");
  for (const char* f : {"kitti/velodyne/000005.bin", "kitti/point_info/000003.bin",
                        "drive.lcmlog", "grid/truth_grid.pgm", "field.yaml"}) {
    EXPECT_EQ(slurp(dir_ / "a" / f), slurp(dir_ / "b" / f)) << f;
  }
  config_.world.seed += 1;
  run("c");
  EXPECT_NE(slurp(dir_ / "a/kitti/velodyne/000005.bin"), slurp(dir_ / "c/kitti/velodyne/000005.bin"));
}

TEST_F(GeneratorTest, RefusesToOverwriteWithoutForce) {
  run("a");
  EXPECT_THROW(run("a"), std::runtime_error);
}

}  // namespace
}  // namespace orchard::vineyard

namespace orchard::vineyard {
namespace {

// lidar.record_rate_hz: 2 Hz records one full 0.1 s sweep every 0.5 s; times, poses, the LCM
// log's sweeps and their point times follow that rate, and the GNSS and truth streams do not
// change with it.
TEST_F(GeneratorTest, RecordRateSpacesTheSweeps) {
  config_.lidar.record_rate_hz = 2.0;
  const GenerateSummary s = run("slow");
  EXPECT_EQ(s.scans, 6);
  const fs::path out = dir_ / "slow";
  std::ifstream times(out / "kitti/times.txt");
  for (int i = 0; i < 6; ++i) {
    double t = -1;
    times >> t;
    EXPECT_NEAR(t, 0.5 * i, 1e-9);
  }
  lcm::LogFile log((out / "drive.lcmlog").string(), "r");
  ASSERT_TRUE(log.good());
  std::map<std::string, int> count;
  std::vector<int64_t> sweep_us;
  while (const lcm::LogEvent* ev = log.readNextEvent()) {
    ++count[ev->channel];
    if (ev->channel != "LIDAR_POINTS") continue;
    orchard::point_cloud_t m;
    ASSERT_GT(m.decode(ev->data, 0, ev->datalen), 0);
    sweep_us.push_back(m.utime);
    for (int k = 0; k < m.num_points; k += 97) EXPECT_LT(m.time_offset_s[k], 0.1f);  // one spin
  }
  ASSERT_EQ(sweep_us.size(), 6u);
  for (std::size_t i = 1; i < sweep_us.size(); ++i) EXPECT_NEAR(sweep_us[i] - sweep_us[i - 1], 500000, 2);
  EXPECT_EQ(count["GNSS_FIX"], 27);   // 10 Hz, t = 0 .. 2.6 s (the last sweep ends at 2.6 s)
  EXPECT_EQ(count["SIM_TRUTH"], 131); // 50 Hz
  const YAML::Node seq = YAML::LoadFile((out / "kitti/sequence.yaml").string());
  EXPECT_DOUBLE_EQ(seq["sweep_interval_s"].as<double>(), 0.5);
  EXPECT_DOUBLE_EQ(seq["sweep_period_s"].as<double>(), 0.1);
}

TEST(GeneratorConfig, RecordRateIsReadAndChecked) {
  EXPECT_DOUBLE_EQ(load_vineyard_config({}, {}, "").lidar.record_rate_hz, 0.0);  // every sweep
  EXPECT_DOUBLE_EQ(load_vineyard_config({}, {"lidar.record_rate_hz=2"}, "").lidar.record_rate_hz, 2.0);
  EXPECT_THROW(load_vineyard_config({}, {"lidar.record_rate_hz=-1"}, ""), common::ConfigError);
  if (!testing::have_metadata()) GTEST_SKIP() << "shared data absent";
  LidarConfig fast;
  fast.record_rate_hz = 20.0;  // faster than the OS1 spins
  try {
    OusterLidar(common::read_ouster_metadata(testing::os1_64_metadata_path()), fast);
    FAIL() << "a record rate above the sensor's must be refused";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("lidar.record_rate_hz"), std::string::npos) << e.what();
  }
}

TEST(GeneratorConfig, DefaultFileIsThePapersPlotAndFullyRead) {
  const GeneratorConfig c = load_generator_config(
      std::string(ORCHARD_SOURCE_DIR) + "/config/vineyard.yaml", "/default/meta.json");
  EXPECT_DOUBLE_EQ(c.world.field.width_m, 132.0);
  EXPECT_DOUBLE_EQ(c.world.field.length_m, 144.0);
  EXPECT_DOUBLE_EQ(c.world.field.row_spacing_m, 3.0);
  EXPECT_DOUBLE_EQ(c.world.datum.latitude_deg, 37.07420);
  EXPECT_DOUBLE_EQ(c.world.datum.longitude_deg, 117.91777);
  EXPECT_EQ(c.lidar_metadata_path, "/default/meta.json");
  EXPECT_EQ(c.drive.route, RouteKind::kInspectionLoop);
}

/// Built-in defaults equal the shipped files (vineyard.yaml + robot.yaml + site.yaml), field by
/// field for what the descriptions give and for the drive, GNSS, grid and output sections.
TEST(GeneratorConfig, DefaultsEqualShippedFiles) {
  const GeneratorConfig a = load_vineyard_config({}, {}, "/m.json");
  const GeneratorConfig b =
      load_vineyard_config(test_support::shipped_config("vineyard.yaml"), {}, "/m.json");
#define SAME(field) EXPECT_EQ(a.field, b.field) << #field
  SAME(world.seed); SAME(world.datum.latitude_deg); SAME(world.datum.longitude_deg);
  SAME(world.datum.height_m); SAME(world.field.width_m); SAME(world.field.length_m);
  SAME(world.field.row_spacing_m); SAME(world.field.headland_m); SAME(world.field.post_spacing_m);
  SAME(world.field.trunk_spacing_m); SAME(world.field.canopy_top_m); SAME(world.field.bins);
  SAME(world.field.gap_probability); SAME(world.field.wire_heights_m);
  SAME(lidar.mount_xyz_m); SAME(lidar.mount_rpy_rad); SAME(lidar.range_noise_sigma_m);
  SAME(lidar.max_range_m); SAME(lidar.min_range_m); SAME(lidar.dropout_probability);
  SAME(lidar.intensity_noise); SAME(lidar.seed); SAME(lidar.threads); SAME(lidar_metadata_path);
  SAME(lidar.record_rate_hz);
  SAME(scene.low_cell_m); SAME(scene.tall_cell_m);
  SAME(drive.route); SAME(drive.first_lane); SAME(drive.lanes_apart); SAME(drive.loop_overlap_m);
  SAME(drive.approach_m); SAME(drive.speed_mps); SAME(drive.accel_mps2); SAME(drive.rate_hz);
  SAME(drive.max_duration_s); SAME(drive.vehicle); SAME(drive.surface); SAME(drive.lookahead_m);
  SAME(drive.plant_seed);
  SAME(gnss.rate_hz); SAME(gnss.sigma_horizontal_m); SAME(gnss.sigma_up_m);
  SAME(gnss.correlation_time_s); SAME(gnss.heading_sigma_deg); SAME(gnss.primary_antenna_m);
  SAME(gnss.secondary_antenna_m); SAME(gnss.seed);
  SAME(grid.resolution_m); SAME(grid.margin_m); SAME(grid.band_low_m); SAME(grid.band_high_m);
  SAME(output.kitti); SAME(output.lcm_log); SAME(output.lcm_organised); SAME(output.truth_rate_hz);
  SAME(output.start_utime);
#undef SAME
  const GeneratorConfig set = load_vineyard_config(
      {}, {"drive.speed_mps=0.8", "robot.frames.T_base_lidar.xyz_m=[0, 0, 1.2]"}, "");
  EXPECT_DOUBLE_EQ(set.drive.speed_mps, 0.8);
  EXPECT_DOUBLE_EQ(set.lidar.mount_xyz_m.z(), 1.2);
}

TEST(GeneratorConfig, BadValuesNameFileLineAndKey) {
  const orchard::test_support::TestDir dir;
  const std::string path = dir.file("vineyard_bad.yaml");
  {
    std::ofstream out(path);
    out << "world:\n  field:\n    row_spacing_m: -3\n";
  }
  try {
    load_generator_config(path, "");
    FAIL() << "no error";
  } catch (const common::ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("vineyard_bad.yaml:3"), std::string::npos) << what;
    EXPECT_NE(what.find("row_spacing_m"), std::string::npos) << what;
  }
  {
    std::ofstream out(path);
    out << "drive:\n  route: zigzag\n";
  }
  EXPECT_THROW(load_generator_config(path, ""), common::ConfigError);
  {
    std::ofstream out(path);
    out << "world:\n  field:\n    row_spacing_mm: 3\n";  // misspelt: used to be a warning
  }
  try {
    load_generator_config(path, "");
    FAIL() << "unknown key accepted";
  } catch (const common::ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("vineyard_bad.yaml:3: world.field.row_spacing_mm: unknown key"),
              std::string::npos) << what;
  }
}

}  // namespace
}  // namespace orchard::vineyard
