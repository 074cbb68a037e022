#include "tools/replay/report.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "common/atomic_file.hpp"
#include "common/config.hpp"
#include "common/image.hpp"
#include "firmware_host/app/controller_config.hpp"
#include "tools/replay/replay_config.hpp"
#include "tools/sim/test_paths.hpp"
#include "tests/support/test_dir.hpp"

namespace orchard::replay {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir(const test_support::TestDir& dir) { return dir.path(); }

SweepResult small_sweep(SweepGrid& grid) {
  const common::Path path = sim::make_smooth_path();
  ResimConfig c;
  c.noise_seeds = 1;
  grid.lookahead_base_m = {0.6, 1.0};
  grid.lookahead_gain_s = {0.3, 1.0};
  grid.integral_gain = {0.5};
  return sweep_gains(path, {0, 0, 0}, GainSet{}, grid, c, {2, false, 0});
}

TEST(Report, BestGainsYamlIsAcceptedByTheControllersOwnConfigReader) {
  const test_support::TestDir test_dir;
  Candidate best, base;
  best.gains = pure_pursuit_gains(0.75, 0.4, 0.3, 0.6, 0.25);
  const fs::path file = temp_dir(test_dir) / "best_gains.yaml";
  common::write_file_atomically(file.string(), gains_yaml(best, base));
  EXPECT_FALSE(fs::exists(file.string() + ".tmp"));
  const firmware::AppConfig app = firmware::load_config(file.string(), {});
  EXPECT_DOUBLE_EQ(app.controller.pure_pursuit.lookahead_base_m, 0.75);
  EXPECT_DOUBLE_EQ(app.controller.pure_pursuit.lookahead_gain_s, 0.4);
  EXPECT_DOUBLE_EQ(app.controller.pure_pursuit.integral_gain, 0.3);
  EXPECT_DOUBLE_EQ(app.controller.pure_pursuit.lookahead_curvature_ratio, 0.25);
  EXPECT_DOUBLE_EQ(app.controller.speed.lateral_accel_max_mps2, 0.6);
}

TEST(Report, SweepTablesAndPlots) {
  const test_support::TestDir test_dir;
  SweepGrid grid;
  const SweepResult sw = small_sweep(grid);
  const std::string csv = sweep_csv(sw);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 1 + 4);  // header, baseline, grid
  EXPECT_EQ(csv.rfind("rank,lookahead_base_m", 0), 0u);
  const std::string md = sweep_markdown(sw, {});
  EXPECT_NE(md.find("| baseline |"), std::string::npos);
  EXPECT_NE(md.find("Objective J ="), std::string::npos);
  const fs::path png = temp_dir(test_dir) / "heat.png";
  plot_heatmap(png.string(), sw, grid);
  const common::RgbImage img = common::read_png(png.string());
  EXPECT_GT(img.width(), 200);
  EXPECT_GT(img.height(), 100);
}

TEST(ReplayConfig, ShippedFileLoads) {
  const ReplayConfig c = load_replay_config(std::string(ORCHARD_SOURCE_DIR) + "/config/replay.yaml");
  EXPECT_EQ(c.grid.size(), 80u);
  EXPECT_EQ(c.resim.rate_hz, 0.0);  // from the log
  EXPECT_EQ(c.resim.noise_seeds, ResimConfig{}.noise_seeds);
  EXPECT_DOUBLE_EQ(c.identify.resample_dt_s, IdentifyConfig{}.resample_dt_s);
}

TEST(ReplayConfig, BadValuesAndUnknownKeysNameFileLineAndKey) {
  const test_support::TestDir test_dir;
  const fs::path file = temp_dir(test_dir) / "bad.yaml";
  std::ofstream(file) << "replay:\n  sweep:\n    lookahead_base_m: [1.0, -2]\n";
  try {
    load_replay_config(file.string());
    FAIL() << "accepted a negative look-ahead";
  } catch (const common::ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("bad.yaml"), std::string::npos) << what;
    EXPECT_NE(what.find("sweep.lookahead_base_m"), std::string::npos) << what;
    EXPECT_NE(what.find(":3"), std::string::npos) << what;
  }
  std::ofstream(file) << "replay:\n  resim:\n    noise_seed: 3\n";
  try {
    load_replay_config(file.string());
    FAIL() << "accepted a misspelt key";
  } catch (const common::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("noise_seed"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace orchard::replay
