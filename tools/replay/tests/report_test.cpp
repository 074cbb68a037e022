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
#include "tests/support/error_of.hpp"
#include "tests/support/shipped_config.hpp"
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
  const firmware::AppConfig app = firmware::load_controller_config({file.string(), {}}, {});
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

/// Built-in defaults equal the shipped files, every field (replay.yaml + robot.yaml + site.yaml),
/// and the re-simulation's antenna is the controller's (replay.yaml once said 0.0, the
/// controller -0.5).
TEST(ReplayConfig, DefaultsEqualShippedFilesEveryField) {
  const ReplayConfig a = load_replay_config(description::ConfigFiles{}, {});
  const ReplayConfig b = load_replay_config(test_support::shipped_config("replay.yaml"), {});
#define SAME(field) EXPECT_EQ(a.field, b.field) << #field
  SAME(identify.resample_dt_s); SAME(identify.max_delay_s); SAME(identify.max_lag_s);
  SAME(identify.min_speed_mps); SAME(identify.max_align_offset_s); SAME(identify.max_evaluations);
  SAME(identify.shared_delay);
  SAME(resim.rate_hz); SAME(resim.chassis_feedback_hz); SAME(resim.timeout_factor);
  SAME(resim.noise_seeds); SAME(resim.seed);
  SAME(resim.weights.row_mean); SAME(resim.weights.row_max); SAME(resim.weights.turn_mean);
  SAME(resim.weights.turn_max); SAME(resim.weights.time_per_s); SAME(resim.weights.unfinished_m);
  SAME(resim.plant.track_width_m); SAME(resim.plant.max_speed_mps);
  SAME(resim.plant.max_yaw_rate_radps); SAME(resim.plant.seed);
  SAME(resim.controller.speed.max_speed_mps); SAME(resim.controller.speed.max_omega_radps);
  SAME(resim.controller.speed.accel_mps2); SAME(resim.controller.speed.decel_mps2);
  SAME(resim.controller.pure_pursuit.lookahead_min_m); SAME(resim.controller.pure_pursuit.lookahead_max_m);
  SAME(resim.controller.goal_tolerance_m); SAME(resim.controller.safety.max_lateral_error_m);
  SAME(resim.controller.antenna.primary_x_m); SAME(resim.controller.antenna.primary_y_m);
  SAME(resim.controller.antenna.heading_offset_rad);
  SAME(resim.receiver.primary_antenna_base_m); SAME(resim.receiver.secondary_antenna_base_m);
  SAME(resim.datum.latitude_deg); SAME(resim.datum.longitude_deg); SAME(resim.datum.height_m);
  SAME(grid.lookahead_base_m); SAME(grid.lookahead_gain_s); SAME(grid.integral_gain);
  SAME(grid.lateral_accel_max_mps2); SAME(grid.lookahead_curvature_ratio);
  SAME(sweep.refine); SAME(sweep.refine_evaluations); SAME(baseline_from_log);
  SAME(baseline.lookahead_base_m); SAME(baseline.lookahead_gain_s); SAME(baseline.integral_gain);
  SAME(baseline.lateral_accel_max_mps2); SAME(baseline.lookahead_curvature_ratio);
#undef SAME
  const firmware::AppConfig controller =
      firmware::load_controller_config(test_support::shipped_config("controller.yaml"), {});
  EXPECT_EQ(b.resim.controller.antenna.primary_x_m, controller.controller.antenna.primary_x_m);
  EXPECT_EQ(b.resim.controller.antenna.primary_x_m, -0.5);
  const ReplayConfig set = load_replay_config(description::ConfigFiles{},
                                              {"replay.resim.seed=7", "robot.limits.accel_mps2=0.8"});
  EXPECT_EQ(set.resim.seed, 7u);
  EXPECT_DOUBLE_EQ(set.resim.controller.speed.accel_mps2, 0.8);
}

TEST(ReplayConfig, BadValuesAndUnknownKeysNameFileLineAndKey) {
  const test_support::TestDir test_dir;
  const fs::path file = temp_dir(test_dir) / "bad.yaml";
  std::ofstream(file) << "replay:\n  sweep:\n    lookahead_base_m: [1.0, -2]\n";
  const auto error = [](auto load) { return test_support::error_of<common::ConfigError>(load); };
  const std::string negative = error([&] { load_replay_config(file.string()); });
  EXPECT_NE(negative.find("bad.yaml"), std::string::npos) << negative;
  EXPECT_NE(negative.find("sweep.lookahead_base_m"), std::string::npos) << negative;
  EXPECT_NE(negative.find(":3"), std::string::npos) << negative;
  std::ofstream(file) << "replay:\n  resim:\n    noise_seed: 3\n";
  const std::string misspelt = error([&] { load_replay_config(file.string()); });
  EXPECT_NE(misspelt.find("noise_seed"), std::string::npos) << misspelt;
  const std::string set_key = error(  // a misspelt --set key
      [] { load_replay_config(description::ConfigFiles{}, {"replay.resim.noise_seed=3"}); });
  EXPECT_NE(set_key.find("--set"), std::string::npos) << set_key;
  EXPECT_NE(set_key.find("noise_seed"), std::string::npos) << set_key;
}

}  // namespace
}  // namespace orchard::replay
