#include "tools/replay/resim.hpp"

#include <gtest/gtest.h>

#include "tools/replay/sweep.hpp"
#include "tools/sim/test_paths.hpp"

namespace orchard::replay {
namespace {

ResimConfig test_config() {
  ResimConfig c;
  c.plant.delay_s = 0.05;
  c.rate_hz = 50.0;
  return c;
}

common::Se2 start_of(const common::Path& p) { return {p[0].x_m, p[0].y_m, p[0].yaw_rad}; }

TEST(Resim, PaperGainsFollowTheSmoothPathToTheEnd) {
  const common::Path path = sim::make_smooth_path();
  const GainSet paper = pure_pursuit_gains(1.0, 1.0, 0.5, 0.5, 0.0);  // Ld0, Kv, Ki, a_lat, unregulated Ld
  const ResimResult r = resimulate(path, start_of(path), paper, test_config(), 1, true);
  EXPECT_TRUE(r.finished) << r.end_state;
  ASSERT_TRUE(r.stats.ok) << r.stats.message;
  // The paper's unregulated 2 m look-ahead cuts the 1.5 m radius turn (its Table 2: up to
  // 1 m in U-turns) and the second row starts with that offset; the rows stay within 0.1 m
  // on average.
  EXPECT_LT(r.stats.row.mean_abs_lateral_m, 0.10);
  EXPECT_LT(r.stats.turn.max_abs_lateral_m, 1.0);
  EXPECT_GT(r.stats.turn.max_abs_lateral_m, 0.05);
  EXPECT_NEAR(r.stats.progress_m, path.length_m(), 0.3);
  // About length / speed plus the ramps.
  EXPECT_GT(r.time_s, path.length_m() / 1.0);
  EXPECT_FALSE(r.trajectory.empty());
}

TEST(Resim, SameSeedSameResultDifferentSeedDifferentNoise) {
  const common::Path path = sim::make_smooth_path();
  const ResimConfig c = test_config();
  const ResimResult a = resimulate(path, start_of(path), GainSet{}, c, 3);
  const ResimResult b = resimulate(path, start_of(path), GainSet{}, c, 3);
  const ResimResult d = resimulate(path, start_of(path), GainSet{}, c, 4);
  EXPECT_EQ(a.objective, b.objective);
  EXPECT_NE(a.objective, d.objective);
}

TEST(Resim, ObjectivePenalisesAnUnfinishedRun) {
  eval::TrackingStats s;
  s.path_length_m = 10.0;
  s.progress_m = 5.0;
  EXPECT_DOUBLE_EQ(objective(s, false, 0.0, {}), 10.0 * 0.5);
  EXPECT_DOUBLE_EQ(objective(s, true, 0.0, {}), 0.0);
  s.row.mean_abs_lateral_m = 0.01;
  s.turn.max_abs_lateral_m = 0.2;
  EXPECT_DOUBLE_EQ(objective(s, true, 0.0, {}), 0.21);
}

TEST(Sweep, TunedGainsBeatPoorGainsAndParallelEqualsSerial) {
  const common::Path path = sim::make_comb_path();
  const ResimConfig c = test_config();
  const GainSet poor = pure_pursuit_gains(2.5, 1.5, 0.0, 0.5, 0.0);
  SweepGrid grid;
  grid.lookahead_base_m = {0.5, 1.0, 2.5};
  grid.lookahead_gain_s = {0.3, 1.5};
  grid.integral_gain = {0.0, 0.5};
  const SweepResult r = sweep_gains(path, start_of(path), poor, grid, c, {2, false, 0});
  ASSERT_EQ(r.ranked.size(), grid.size());
  EXPECT_LT(r.best().result.objective, 0.8 * r.baseline.result.objective);
  for (std::size_t i = 1; i < r.ranked.size(); ++i) {
    EXPECT_LE(r.ranked[i - 1].result.objective, r.ranked[i].result.objective);
  }
  const auto points = grid_points(grid);
  const auto serial = evaluate_parallel(path, start_of(path), points, c, 1);
  const auto parallel = evaluate_parallel(path, start_of(path), points, c, 2);
  for (std::size_t i = 0; i < points.size(); ++i) {
    EXPECT_EQ(serial[i].objective, parallel[i].objective);
  }
}

TEST(Sweep, GridCoversTheNewModesLawLqrWeightsAndEstimatorNoise) {
  SweepGrid grid;
  grid.lookahead_base_m = {1.0};
  grid.lookahead_gain_s = {1.0};
  grid.integral_gain = {0.5};
  grid.law = {firmware::TrackingLaw::kLateralLqr, firmware::TrackingLaw::kPurePursuit};
  grid.lqr_weight_lateral = {1000.0, 2500.0, 6000.0};
  grid.estimator_yaw_noise_rad2pm = {2e-5, 6e-5};
  const auto points = grid_points(grid);
  ASSERT_EQ(points.size(), 12u);
  ASSERT_EQ(grid.size(), 12u);
  int lqr = 0;
  for (const GainSet& g : points) {
    ASSERT_TRUE(g.law && g.lqr_weight_lateral && g.estimator_yaw_noise_rad2pm);
    EXPECT_FALSE(g.lqr_weight_omega);  // not listed: not swept
    lqr += *g.law == firmware::TrackingLaw::kLateralLqr;
    const firmware::ControllerConfig c = with_gains(firmware::paper_controller_config(), g);
    EXPECT_EQ(c.law, *g.law);
    EXPECT_DOUBLE_EQ(c.lqr.weight_lateral, *g.lqr_weight_lateral);
    EXPECT_DOUBLE_EQ(c.lqr.weight_omega, firmware::LateralLqrConfig{}.weight_omega);
    EXPECT_DOUBLE_EQ(c.estimator.yaw_noise_rad2pm, *g.estimator_yaw_noise_rad2pm);
  }
  EXPECT_EQ(lqr, 6);
}

TEST(Sweep, TheLqrOnTheEstimatorBeatsThePapersLawInReSimulation) {
  const common::Path path = sim::make_smooth_path();
  const ResimConfig c = test_config();
  GainSet paper;  // the paper's gains on the paper's law (the ResimConfig default)
  GainSet ours = paper;
  ours.law = firmware::TrackingLaw::kLateralLqr;
  ResimConfig with_estimator = c;
  with_estimator.controller.estimator_enabled = true;
  // The controller's lever arm must be the receiver's (the estimator fuses it exactly).
  with_estimator.controller.antenna.primary_x_m = c.receiver.primary_antenna_base_m.x();
  with_estimator.controller.antenna.primary_y_m = c.receiver.primary_antenna_base_m.y();
  const ResimResult a = evaluate_gains(path, start_of(path), paper, c);
  const ResimResult b = evaluate_gains(path, start_of(path), ours, with_estimator);
  EXPECT_TRUE(b.finished) << b.end_state;
  EXPECT_LT(b.stats.row.mean_abs_lateral_m, a.stats.row.mean_abs_lateral_m);
  EXPECT_LT(b.objective, a.objective);
}

TEST(Identify, EstimatorSettingsFollowTheIdentifiedNoise) {
  PlantIdentification id;
  id.gnss.sigma_position_m = 0.015;
  id.gnss.sigma_heading_rad = 0.006;
  id.gnss.latency_s = 0.05;
  id.slip.ok = true;
  id.slip.icr_expansion_base = 1.12;
  const firmware::StateEstimatorConfig e = estimator_for(id, {});
  EXPECT_DOUBLE_EQ(e.rtk_sigma_fixed_m, 0.015);
  EXPECT_DOUBLE_EQ(e.heading_sigma_rad, 0.006);
  EXPECT_DOUBLE_EQ(e.gnss_min_latency_s, 0.05);
  EXPECT_DOUBLE_EQ(e.icr_expansion_prior, 1.12);
  PlantIdentification none;  // nothing identified: the defaults stay
  EXPECT_DOUBLE_EQ(estimator_for(none, {}).icr_expansion_prior,
                   firmware::StateEstimatorConfig{}.icr_expansion_prior);
}

}  // namespace
}  // namespace orchard::replay
