// The replay pipeline on a recorded run of the controller core and the simulator's plant:
// re-scoring equals the live statistics, identification recovers the plant, tuning from
// deliberately poor gains improves the objective.
#include <gtest/gtest.h>

#include "tools/replay/infer_gains.hpp"
#include "tools/replay/lcm_decode.hpp"
#include "tools/replay/score.hpp"
#include "tools/replay/sweep.hpp"
#include "tools/replay/tests/synthetic_run.hpp"
#include "tools/sim/test_paths.hpp"

namespace orchard::replay {
namespace {

ResimConfig known_plant() {
  ResimConfig c;
  c.plant.speed_lag_s = 0.15;
  c.plant.yaw_rate_lag_s = 0.12;
  c.plant.delay_s = 0.06;
  c.plant.surface = sim::surface_preset("loose_soil");
  c.rate_hz = 50.0;
  c.noise_seeds = 1;
  return c;
}

const GainSet kPoor = pure_pursuit_gains(2.0, 1.5, 0.0, 0.5, 0.0);  // the paper's law, too long a look-ahead

class Pipeline : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    path_ = new common::Path(sim::make_smooth_path());
    run_ = new testing::SyntheticRun(
        testing::record_synthetic_run(*path_, kPoor, known_plant(), 9));
  }
  static void TearDownTestSuite() {
    delete run_;
    delete path_;
  }
  static RunLog decoded() { return decode_run(parse_event_log(run_->log_bytes)); }
  static common::Path* path_;
  static testing::SyntheticRun* run_;
};
common::Path* Pipeline::path_ = nullptr;
testing::SyntheticRun* Pipeline::run_ = nullptr;

TEST_F(Pipeline, ReplayedStatisticsEqualTheLiveRun) {
  const RunLog run = decoded();
  EXPECT_TRUE(missing_channels(run, Task::kTune).empty());
  const RunScore sc = score_run(run);
  ASSERT_TRUE(sc.stats.ok) << sc.stats.message;
  EXPECT_EQ(sc.source, TrajectorySource::kSimTruth);
  const eval::TrackingStats& live = run_->live.stats;
  EXPECT_EQ(sc.stats.overall.samples, live.overall.samples);
  EXPECT_DOUBLE_EQ(sc.stats.row.mean_abs_lateral_m, live.row.mean_abs_lateral_m);
  EXPECT_DOUBLE_EQ(sc.stats.row.max_abs_lateral_m, live.row.max_abs_lateral_m);
  EXPECT_DOUBLE_EQ(sc.stats.turn.mean_abs_lateral_m, live.turn.mean_abs_lateral_m);
  EXPECT_DOUBLE_EQ(sc.stats.turn.max_abs_lateral_m, live.turn.max_abs_lateral_m);
  EXPECT_NEAR(sc.stats.overall.time_s, live.overall.time_s, 1e-3);
  EXPECT_TRUE(sc.timing.ok);
  EXPECT_DOUBLE_EQ(sc.timing.loop.rate_hz, 50.0);
  EXPECT_NEAR(sc.timing.command_period_p50_ms, 20.0, 1e-3);
  EXPECT_EQ(sc.timing.cycle_gaps, 0);
}

TEST_F(Pipeline, IdentificationRecoversLagAndSlipOfTheClosedLoopRun) {
  const PlantIdentification id = identify_plant(decoded(), {});
  ASSERT_TRUE(id.ok());
  const sim::VehiclePlantConfig truth = known_plant().plant;
  EXPECT_NEAR(id.speed.lag_s, truth.speed_lag_s, 0.1 * truth.speed_lag_s);
  EXPECT_NEAR(id.yaw_rate.lag_s, truth.yaw_rate_lag_s, 0.1 * truth.yaw_rate_lag_s);
  EXPECT_NEAR(id.yaw_rate.delay_s, truth.delay_s, 0.1 * truth.delay_s);
  ASSERT_TRUE(id.slip.ok) << id.slip.message;
  EXPECT_NEAR(id.slip.longitudinal_slip, truth.surface.longitudinal_slip,
              0.1 * truth.surface.longitudinal_slip);
  // The closed-loop run turns at one rate only (the U-turn): the effective expansion there
  // is what is identifiable, and what matters for re-simulation.
  const double w_turn = 1.0 / 1.5;
  const double alpha_true =
      truth.surface.icr_expansion_base + truth.surface.icr_expansion_per_radps * w_turn;
  const double alpha_id = id.slip.icr_expansion_base + id.slip.icr_expansion_per_radps * w_turn;
  EXPECT_NEAR(alpha_id, alpha_true, 0.05 * alpha_true);
  EXPECT_TRUE(id.gnss.from_truth);
  EXPECT_NEAR(id.gnss.rate_hz, 10.0, 0.2);
  EXPECT_NEAR(id.gnss.sigma_heading_rad, 0.2 * M_PI / 180.0, 0.03 * M_PI / 180.0);
  EXPECT_NEAR(id.gnss.sigma_position_m, std::hypot(0.009, 0.004), 0.003);
  // Receiver latency 20 ms plus up to one 20 ms control cycle until the fix is used.
  EXPECT_GT(id.gnss.latency_s, 0.015);
  EXPECT_LT(id.gnss.latency_s, 0.045);
}

// The state names are the controller's own, in capitals; a value it does not have is UNKNOWN.
TEST(ControllerStateName, TheControllersNamesInCapitals) {
  EXPECT_EQ(controller_state_name(0), "IDLE");
  EXPECT_EQ(controller_state_name(1), "FOLLOWING");
  EXPECT_EQ(controller_state_name(4), "ESTOP");
  EXPECT_EQ(controller_state_name(5), "FAULT");
  EXPECT_EQ(controller_state_name(6), "STOPPING");
  EXPECT_EQ(controller_state_name(7), "UNKNOWN");
  EXPECT_EQ(controller_state_name(-1), "UNKNOWN");
}

TEST(InferGains, RegulatedLookaheadIsLeftOutOfTheFit) {
  // Paper gains with the curvature regulation on: Ld is shortened before the U-turn.
  const common::Path path = sim::make_smooth_path();
  ResimConfig c = known_plant();
  const GainSet regulated = pure_pursuit_gains(1.2, 0.7, 0.5, 0.5, 0.5);
  const auto rec = testing::record_synthetic_run(path, regulated, c, 4);
  const InferredGains g = infer_gains(decode_run(parse_event_log(rec.log_bytes)), GainSet{});
  ASSERT_TRUE(g.lookahead_ok) << g.message;
  EXPECT_NEAR(g.gains.lookahead_base_m, 1.2, 1e-3);
  EXPECT_NEAR(g.gains.lookahead_gain_s, 0.7, 1e-3);
  ASSERT_TRUE(g.integral_ok) << g.message;
  EXPECT_NEAR(g.gains.integral_gain, 0.5, 1e-3);
}

TEST_F(Pipeline, RecordedGainsAreReadBackFromTracking) {
  const InferredGains g = infer_gains(decoded(), GainSet{});
  ASSERT_TRUE(g.lookahead_ok) << g.message;
  EXPECT_NEAR(g.gains.lookahead_base_m, kPoor.lookahead_base_m, 1e-6);
  EXPECT_NEAR(g.gains.lookahead_gain_s, kPoor.lookahead_gain_s, 1e-6);
}

TEST_F(Pipeline, TunedGainsImproveTheObjectiveInReSimulation) {
  const RunLog run = decoded();
  const PlantIdentification id = identify_plant(run, {});
  ResimConfig rc;
  rc.plant = to_plant_config(id, sim::VehiclePlantConfig{});
  rc.receiver = receiver_for(id.gnss, rc.receiver);
  rc.rate_hz = 50.0;
  SweepGrid grid;
  grid.lookahead_base_m = {0.6, 1.0, 2.0};
  grid.lookahead_gain_s = {0.3, 0.8, 1.5};
  grid.integral_gain = {0.0, 0.5};
  const common::Se2 start{run.truth[0].x_m, run.truth[0].y_m, run.truth[0].yaw_rad};
  const SweepResult sw = sweep_gains(*run.tracked_path(), start, kPoor, grid, rc, {2, true, 10});
  EXPECT_LT(sw.best().result.objective, 0.8 * sw.baseline.result.objective);
  // The re-simulated baseline resembles the recorded run (same gains, identified plant).
  EXPECT_NEAR(sw.baseline.result.stats.turn.max_abs_lateral_m,
              run_->live.stats.turn.max_abs_lateral_m,
              0.25 * run_->live.stats.turn.max_abs_lateral_m);
  // And the tuned gains win again on the true plant with fresh noise.
  const common::Se2 s0{(*path_)[0].x_m, (*path_)[0].y_m, (*path_)[0].yaw_rad};
  const double fresh_best = resimulate(*path_, s0, sw.best().gains, known_plant(), 77).objective;
  const double fresh_poor = resimulate(*path_, s0, kPoor, known_plant(), 77).objective;
  EXPECT_LT(fresh_best, 0.8 * fresh_poor);
}

TEST_F(Pipeline, TruncatedLogKeepsTheGoodPart) {
  std::vector<uint8_t> bytes = run_->log_bytes;
  bytes.resize(bytes.size() / 2 + 7);
  const EventLog log = parse_event_log(bytes);
  ASSERT_EQ(log.errors.size(), 1u);
  EXPECT_TRUE(log.truncated);
  const RunLog run = decode_run(log);
  const RunScore sc = score_run(run);
  ASSERT_TRUE(sc.stats.ok);
  EXPECT_LT(sc.stats.progress_m, 0.7 * path_->length_m());
  EXPECT_GT(sc.stats.progress_m, 0.3 * path_->length_m());
}

}  // namespace
}  // namespace orchard::replay
