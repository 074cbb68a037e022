// The controller core against the simulated robot, in-process on simulated time: it follows
// the paper's smooth two-row path, and each scripted fault ends in the stop the controller
// specifies (e-stop, controlled stop on RTK loss, fault on chassis link loss).
#include "tools/sim/closed_loop.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "tools/eval/tracking_stats.hpp"
#include "tools/sim/test_paths.hpp"

using namespace orchard::sim;
using orchard::firmware::ControllerState;
using orchard::firmware::FaultReason;

namespace {

orchard::common::Path short_path() {
  TwoRowConfig c;
  c.row_length_m = 8.0;
  return make_smooth_path(c);
}

ClosedLoopConfig base(double rate_hz = 10.0) {
  ClosedLoopConfig c;
  c.control_rate_hz = rate_hz;
  c.controller.antenna = antenna_for(c.sim.rtk);
  c.timeout_s = 120.0;
  return c;
}

// Speed at the first truth sample at or after t.
double speed_at(const ClosedLoopResult& r, double t) {
  for (const auto& s : r.truth) {
    if (s.t_s >= t) return s.v_mps;
  }
  return r.truth.back().v_mps;
}

bool entered(const ClosedLoopResult& r, ControllerState st, FaultReason why = FaultReason::kNone) {
  for (const auto& c : r.states) {
    if (c.state == st && (why == FaultReason::kNone || c.fault == why)) return true;
  }
  return false;
}

}  // namespace

TEST(ClosedLoop, FollowsTheSmoothTwoRowPathToTheEndAndStops) {
  const auto path = short_path();
  for (double rate : {10.0, 50.0}) {
    const ClosedLoopResult r = run_closed_loop(base(rate), path);
    EXPECT_EQ(r.final_state, ControllerState::kFinished) << rate;
    EXPECT_FALSE(r.timed_out);
    EXPECT_EQ(r.nmea_bad, 0);
    const auto st = orchard::eval::evaluate_tracking(path, r.truth);
    ASSERT_TRUE(st.ok);
    EXPECT_NEAR(st.progress_m, path.length_m(), 0.2);
    EXPECT_LT(st.end_distance_m, 0.2);
    // Loose bounds (the Table 2 figures come from orchard-sim-experiment): on the path.
    EXPECT_LT(st.row.mean_abs_lateral_m, 0.05) << rate;
    EXPECT_LT(st.overall.max_abs_lateral_m, 0.3) << rate;
    EXPECT_NEAR(r.truth.back().v_mps, 0.0, 0.02);
  }
}

TEST(ClosedLoop, RepeatableForASeed) {
  const auto path = short_path();
  const ClosedLoopResult a = run_closed_loop(base(), path), b = run_closed_loop(base(), path);
  ASSERT_EQ(a.truth.size(), b.truth.size());
  EXPECT_EQ(a.truth.back().x_m, b.truth.back().x_m);
}

TEST(ClosedLoop, ScriptedEstopStopsTheRobotAndLatches) {
  ClosedLoopConfig c = base();
  c.sim.events = {parse_event("estop@6")};
  const ClosedLoopResult r = run_closed_loop(c, short_path());
  EXPECT_GT(speed_at(r, 5.9), 0.5);
  EXPECT_LT(std::abs(speed_at(r, 6.3)), 0.01);  // the chassis brakes at once
  EXPECT_TRUE(entered(r, ControllerState::kEstop));
  EXPECT_EQ(r.final_state, ControllerState::kEstop);
}

TEST(ClosedLoop, RtkSilenceGivesAControlledStop) {
  ClosedLoopConfig c = base();
  c.controller = orchard::firmware::paper_controller_config(c.controller);  // gnss_timeout_s
  c.sim.events = {parse_event("rtk_silence@6+20")};
  const ClosedLoopResult r = run_closed_loop(c, short_path());
  EXPECT_TRUE(entered(r, ControllerState::kFault, FaultReason::kGnssStale));
  EXPECT_GT(speed_at(r, 6.0), 0.5);
  // Controlled: decelerating (not braked), stopped within about v / stop_decel + lags.
  EXPECT_GT(std::abs(speed_at(r, 6.45)), 0.05);
  EXPECT_LT(std::abs(speed_at(r, 8.0)), 0.02);
}

TEST(ClosedLoop, RtkSilenceWithTheEstimatorStopsAtTheBackstop) {
  ClosedLoopConfig c = base();  // estimator_gnss_timeout_s 2 s
  c.sim.events = {parse_event("rtk_silence@6+20")};
  const ClosedLoopResult r = run_closed_loop(c, short_path());
  EXPECT_TRUE(entered(r, ControllerState::kFault, FaultReason::kGnssStale));
  EXPECT_GT(speed_at(r, 7.9), 0.5);  // carried on the odometry
  EXPECT_GT(std::abs(speed_at(r, 8.45)), 0.05);
  EXPECT_LT(std::abs(speed_at(r, 10.0)), 0.02);
}

TEST(ClosedLoop, NoFixAndFloatAreFaultsUnlessFloatIsAllowed) {
  ClosedLoopConfig c = base();
  c.sim.events = {parse_event("rtk_no_fix@6+20")};
  EXPECT_TRUE(entered(run_closed_loop(c, short_path()), ControllerState::kFault));
  c.sim.events = {parse_event("rtk_float@6+3")};
  EXPECT_TRUE(entered(run_closed_loop(c, short_path()), ControllerState::kFault, FaultReason::kFixQuality));
  c.controller.safety.allow_rtk_float = true;
  c.controller.safety.min_fix_quality = 5;
  const ClosedLoopResult r = run_closed_loop(c, short_path());
  EXPECT_EQ(r.final_state, ControllerState::kFinished);
}

TEST(ClosedLoop, ChassisLinkLossIsAFault) {
  ClosedLoopConfig c = base();
  c.sim.events = {parse_event("chassis_link_loss@6+5")};
  const ClosedLoopResult r = run_closed_loop(c, short_path());
  EXPECT_TRUE(entered(r, ControllerState::kFault, FaultReason::kChassisFeedbackLost));
  // Commands unheard: the chassis's 500 ms timeout stops it (1 m/s^2 ramp).
  EXPECT_LT(std::abs(speed_at(r, 8.2)), 0.02);
}
