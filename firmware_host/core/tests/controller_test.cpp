#include "firmware_host/core/controller.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace orchard::firmware {
namespace {

using common::Path;
constexpr int64_t kMs = 1'000'000;

Path straight_path(double length_m) {
  std::vector<Eigen::Vector2d> pts;
  for (double x = 0.0; x <= length_m + 1e-9; x += 0.05) pts.emplace_back(x, 0.0);
  return Path::from_points(pts, 1.0);
}

/// A controller with healthy inputs at 50 Hz; the robot moves by the commands (unicycle).
class Harness {
 public:
  explicit Harness(ControllerConfig cfg = {}) : controller(cfg), path(straight_path(20.0)) {
    in.dt_s = 0.02;
    in.gnss_quality = 4;
    in.heading_true_deg = 90.0;  // east
    in.path = {&path, 7, true};
  }
  ControllerOutput step(Request req = Request::kNone, int64_t path_id = 0) {
    t_ns += 20 * kMs;
    in.now_ns = t_ns;
    if (gnss_ok) in.gnss_position_time_ns = t_ns;
    if (gnss_ok && heading_ok) in.gnss_heading_time_ns = t_ns;
    if (chassis_ok) in.chassis_time_ns = t_ns;
    in.request = req;
    in.request_path_id = path_id;
    out = controller.step(in);
    // move: x += v dt along yaw, yaw += omega dt
    yaw += out.omega_radps * in.dt_s;
    x += out.v_mps * in.dt_s * std::cos(yaw);
    y += out.v_mps * in.dt_s * std::sin(yaw);
    in.antenna_east_m = x;
    in.antenna_north_m = y;
    in.heading_true_deg = 90.0 - yaw * 180.0 / M_PI;
    in.chassis_v_mps = out.v_mps;
    return out;
  }
  void run(int cycles) {
    for (int i = 0; i < cycles; ++i) step();
  }
  /// Steps until v reaches zero (at most n cycles); returns the cycles taken.
  int run_until_stopped(int n = 500) {
    for (int i = 0; i < n; ++i) {
      if (step().v_mps == 0.0) return i + 1;
    }
    return -1;
  }

  Controller controller;
  Path path;
  ControllerInputs in;
  ControllerOutput out;
  int64_t t_ns = 1000 * kMs;
  bool gnss_ok = true;
  bool heading_ok = true;
  bool chassis_ok = true;
  double x = 0.0, y = 0.0, yaw = 0.0;
};

void expect_decelerates_then_zero(Harness& h, ControllerState state) {
  const double v0 = h.out.v_mps;
  ASSERT_GT(v0, 0.3);
  h.step();
  EXPECT_EQ(h.out.state, state);
  EXPECT_FALSE(h.out.enabled);
  EXPECT_GT(h.out.v_mps, 0.0);      // not an instant stop...
  EXPECT_LT(h.out.v_mps, v0);       // ...but slowing
  const int n = h.run_until_stopped();
  EXPECT_GT(n, 0);
  EXPECT_LE(n, static_cast<int>(v0 / (1.5 * 0.02)) + 2);  // at stop_decel
  h.run(5);
  EXPECT_EQ(h.out.v_mps, 0.0);
  EXPECT_EQ(h.out.omega_radps, 0.0);
  EXPECT_EQ(h.out.state, state);
}

/// Starts and drives until cruising.
void cruise(Harness& h) {
  h.step(Request::kStart, 7);
  ASSERT_EQ(h.out.state, ControllerState::kFollowing);
  h.run(150);
  ASSERT_EQ(h.out.state, ControllerState::kFollowing);
  ASSERT_GT(h.out.v_mps, 0.5);
}

TEST(Controller, IdleCommandsZero) {
  Harness h;
  h.run(10);
  EXPECT_EQ(h.out.state, ControllerState::kIdle);
  EXPECT_EQ(h.out.v_mps, 0.0);
  EXPECT_FALSE(h.out.enabled);
  EXPECT_TRUE(h.out.pose_valid);
}

TEST(Controller, StartFollowFinish) {
  Harness h;
  cruise(h);
  EXPECT_TRUE(h.out.enabled);
  EXPECT_EQ(h.out.path_id, 7);
  for (int i = 0; i < 3000 && h.out.state == ControllerState::kFollowing; ++i) h.step();
  EXPECT_EQ(h.out.state, ControllerState::kFinished);
  EXPECT_EQ(h.out.v_mps, 0.0);
  EXPECT_NEAR(h.x, 20.0, 0.2);
  EXPECT_LT(std::abs(h.y), 0.01);
  h.x = 0.0;  // carried back to the start: a new START from FINISHED
  h.in.antenna_east_m = 0.0;
  h.run(21);  // the estimator gates the jump out for 20 fixes, then starts again from them
  h.step(Request::kStart, 7);
  EXPECT_EQ(h.out.state, ControllerState::kFollowing);
}

TEST(Controller, PauseResumeStop) {
  Harness h;
  cruise(h);
  h.step(Request::kPause);
  EXPECT_EQ(h.out.state, ControllerState::kPaused);
  h.run_until_stopped();
  h.run(3);
  EXPECT_EQ(h.out.v_mps, 0.0);
  h.step(Request::kResume);
  EXPECT_EQ(h.out.state, ControllerState::kFollowing);
  h.run(100);
  EXPECT_GT(h.out.v_mps, 0.3);
  h.step(Request::kStop);
  EXPECT_EQ(h.out.state, ControllerState::kStopping);
  EXPECT_GT(h.out.v_mps, 0.0);
  h.run_until_stopped();
  EXPECT_EQ(h.out.state, ControllerState::kIdle);
}

/// The two e-stop sources: the GPIO line, and the chassis reporting its own e-stop (vehicle
/// state 1); the controller latches either the same way.
struct EstopSource {
  const char* name;
  void (*press)(Harness&, bool pressed);
};

class ControllerEstop : public ::testing::TestWithParam<EstopSource> {};

TEST_P(ControllerEstop, LatchedUntilReleasedAndReset) {
  Harness h;
  cruise(h);
  GetParam().press(h, true);
  h.step();
  EXPECT_EQ(h.out.state, ControllerState::kEstop);
  EXPECT_EQ(h.out.v_mps, 0.0);  // immediate zero
  EXPECT_EQ(h.out.omega_radps, 0.0);
  h.step(Request::kResetEstop);  // still pressed: stays
  EXPECT_EQ(h.out.state, ControllerState::kEstop);
  GetParam().press(h, false);
  h.run(5);
  EXPECT_EQ(h.out.state, ControllerState::kEstop);  // released but not reset
  h.step(Request::kStart, 7);
  EXPECT_EQ(h.out.state, ControllerState::kEstop);  // start refused
  h.step(Request::kResetEstop);
  EXPECT_EQ(h.out.state, ControllerState::kIdle);
}

TEST_P(ControllerEstop, OverridesFault) {
  Harness h;
  cruise(h);
  h.in.can_write_failures = 10;
  h.step();
  EXPECT_EQ(h.out.state, ControllerState::kFault);
  GetParam().press(h, true);
  h.step();
  EXPECT_EQ(h.out.state, ControllerState::kEstop);
  EXPECT_EQ(h.out.v_mps, 0.0);
}

const EstopSource kEstopSources[] = {
    {"Line", [](Harness& h, bool pressed) { h.in.estop_line = pressed; }},
    {"ChassisReported",
     [](Harness& h, bool pressed) { h.in.chassis_vehicle_state = pressed ? 1 : 0; }},
};

INSTANTIATE_TEST_SUITE_P(Sources, ControllerEstop, ::testing::ValuesIn(kEstopSources),
                         [](const auto& info) { return std::string(info.param.name); });

struct FaultCase {
  const char* name;
  FaultReason reason;
  void (*inject)(Harness&);
};

class ControllerFault : public ::testing::TestWithParam<FaultCase> {};

TEST_P(ControllerFault, ControlledStopLatchedWithReason) {
  Harness h;
  cruise(h);
  GetParam().inject(h);
  expect_decelerates_then_zero(h, ControllerState::kFault);
  EXPECT_EQ(h.out.fault, GetParam().reason) << to_string(h.out.fault);
  h.step(Request::kStart, 7);  // latched: start refused
  EXPECT_EQ(h.out.state, ControllerState::kFault);
  EXPECT_EQ(h.out.v_mps, 0.0);
}

const FaultCase kFaults[] = {
    // With the estimator the age timeouts are a 2 s backstop (100 cycles).
    {"GnssStale", FaultReason::kGnssStale, [](Harness& h) { h.gnss_ok = false; h.run(100); }},
    {"FixFloat", FaultReason::kFixQuality, [](Harness& h) { h.in.gnss_quality = 5; }},
    {"FixNone", FaultReason::kFixQuality, [](Harness& h) { h.in.gnss_quality = 1; }},
    {"HeadingMissing", FaultReason::kHeadingMissing,
     [](Harness& h) { h.heading_ok = false; h.run(100); }},
    {"ChassisLost", FaultReason::kChassisFeedbackLost,
     [](Harness& h) { h.chassis_ok = false; h.run(25); }},
    {"ChassisException", FaultReason::kChassisError,
     [](Harness& h) { h.in.chassis_vehicle_state = 2; }},
    {"CanWrites", FaultReason::kCanWriteFailed, [](Harness& h) { h.in.can_write_failures = 5; }},
    {"PathReplacedInvalid", FaultReason::kInvalidPath, [](Harness& h) { h.in.path.valid = false; }},
    // A 2 m jump: the estimator gates it out for 20 fixes, then starts again from the fixes.
    {"LateralError", FaultReason::kLateralError,
     [](Harness& h) { h.y += 2.0; h.in.antenna_north_m = h.y; h.run(19); }},
};

INSTANTIATE_TEST_SUITE_P(Faults, ControllerFault, ::testing::ValuesIn(kFaults),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(Controller, ValidPathReplacedStopsToIdleThenStartsOnIt) {
  Harness h;
  cruise(h);
  h.in.path.path_id = 8;  // a new valid path arrived
  h.step();
  EXPECT_EQ(h.out.state, ControllerState::kStopping);
  EXPECT_GT(h.out.v_mps, 0.0);
  h.run_until_stopped();
  EXPECT_EQ(h.out.state, ControllerState::kIdle);
  h.step(Request::kStart, 8);
  EXPECT_EQ(h.out.state, ControllerState::kFollowing);
  EXPECT_EQ(h.out.path_id, 8);
}

TEST(Controller, StopFromFinishedAndIgnoredRequests) {
  Harness h;
  h.step(Request::kPause);  // nothing to pause
  EXPECT_EQ(h.out.state, ControllerState::kIdle);
  h.step(Request::kResume);
  EXPECT_EQ(h.out.state, ControllerState::kIdle);
  h.step(Request::kResetFault);
  EXPECT_EQ(h.out.state, ControllerState::kIdle);
  cruise(h);
  for (int i = 0; i < 3000 && h.out.state == ControllerState::kFollowing; ++i) h.step();
  ASSERT_EQ(h.out.state, ControllerState::kFinished);
  h.step(Request::kStop);
  EXPECT_EQ(h.out.state, ControllerState::kIdle);
  EXPECT_EQ(h.out.v_mps, 0.0);
}

TEST(Controller, StaleGnssStepsAreCountedAfterTimeoutOnly) {
  Harness h(paper_controller_config());  // the raw fix: gnss_timeout_s
  cruise(h);
  h.gnss_ok = false;
  h.run(24);  // 480 ms < 500 ms timeout
  EXPECT_EQ(h.out.state, ControllerState::kFollowing);
  h.run(2);
  EXPECT_EQ(h.out.state, ControllerState::kFault);
  EXPECT_EQ(h.out.fault, FaultReason::kGnssStale);
}

TEST(Controller, WithTheEstimatorGnssOutagesRideOnTheOdometryUntilTheBackstop) {
  Harness h;
  cruise(h);
  h.gnss_ok = false;
  h.run(98);  // 1.96 s < estimator_gnss_timeout_s (2 s): the sigma stays small
  EXPECT_EQ(h.out.state, ControllerState::kFollowing);
  EXPECT_LT(h.out.estimate.position_sigma_m, h.controller.config().safety.max_position_sigma_m);
  h.run(3);
  EXPECT_EQ(h.out.state, ControllerState::kFault);
  EXPECT_EQ(h.out.fault, FaultReason::kGnssStale);
}

TEST(Controller, StartNeedsAFreshFixEvenWithTheEstimator) {
  Harness h;
  h.run(10);
  h.gnss_ok = false;
  h.run(30);  // 0.6 s > gnss_timeout_s: too old to set off on
  h.step(Request::kStart, 7);
  EXPECT_EQ(h.out.state, ControllerState::kFault);
  EXPECT_EQ(h.out.fault, FaultReason::kGnssStale);
}

TEST(Controller, PositionSigmaAboveTheLimitIsAFault) {
  ControllerConfig cfg;
  cfg.safety.max_position_sigma_m = 0.02;
  Harness h(cfg);
  cruise(h);
  h.gnss_ok = false;  // dead reckoning: the sigma grows, the 2 s backstop is not reached
  for (int i = 0; i < 100 && h.out.state == ControllerState::kFollowing; ++i) h.step();
  EXPECT_EQ(h.out.state, ControllerState::kFault);
  EXPECT_EQ(h.out.fault, FaultReason::kPositionUncertain);
  EXPECT_GT(h.out.estimate.position_sigma_m, 0.02);
}

TEST(Controller, HeadingSigmaAboveTheLimitIsAFault) {
  ControllerConfig cfg;
  cfg.safety.max_heading_sigma_rad = 0.004;
  Harness h(cfg);
  cruise(h);
  h.heading_ok = false;
  for (int i = 0; i < 100 && h.out.state == ControllerState::kFollowing; ++i) h.step();
  EXPECT_EQ(h.out.state, ControllerState::kFault);
  EXPECT_EQ(h.out.fault, FaultReason::kHeadingUncertain);
}

TEST(Controller, PaperModeIsThePurePursuitOnTheRawFix) {
  Harness h(paper_controller_config());
  cruise(h);
  EXPECT_FALSE(h.out.estimate.valid);
  EXPECT_GT(h.out.tracking.lookahead_m, 1.0);  // Ld = Ld0 + Kv |v|
  Harness lqr;
  cruise(lqr);
  EXPECT_TRUE(lqr.out.estimate.valid);
  EXPECT_NEAR(lqr.out.T_map_base.x_m, lqr.x, 0.05);
}

TEST(Controller, RtkFloatAllowedByConfig) {
  ControllerConfig cfg;
  cfg.safety.allow_rtk_float = true;
  Harness h(cfg);
  h.in.gnss_quality = 5;
  cruise(h);
  h.run(20);
  EXPECT_EQ(h.out.state, ControllerState::kFollowing);
}

TEST(Controller, StartRefusedIntoFaultWhenNotReady) {
  {
    Harness h;
    h.step(Request::kStart, 99);  // unknown path id
    EXPECT_EQ(h.out.state, ControllerState::kFault);
    EXPECT_EQ(h.out.fault, FaultReason::kInvalidPath);
    h.step(Request::kResetFault);
    EXPECT_EQ(h.out.state, ControllerState::kIdle);
    EXPECT_EQ(h.out.fault, FaultReason::kNone);
  }
  {
    Harness h;
    h.in.path = {};
    h.step(Request::kStart, 0);
    EXPECT_EQ(h.out.fault, FaultReason::kInvalidPath);
  }
  {
    Harness h;
    h.in.gnss_quality = 0;
    h.step(Request::kStart, 7);
    EXPECT_EQ(h.out.fault, FaultReason::kFixQuality);
    EXPECT_EQ(h.out.v_mps, 0.0);
  }
  {
    Harness h;
    h.chassis_ok = false;
    h.step(Request::kStart, 7);
    EXPECT_EQ(h.out.fault, FaultReason::kChassisFeedbackLost);
  }
}

TEST(Controller, IdleDoesNotFaultBeforeChassisAppears) {
  Harness h;
  h.chassis_ok = false;
  h.gnss_ok = false;
  h.in.gnss_position_time_ns = h.in.gnss_heading_time_ns = 0;
  h.run(100);
  EXPECT_EQ(h.out.state, ControllerState::kIdle);
  EXPECT_FALSE(h.out.pose_valid);
  h.chassis_ok = true;
  h.run(2);
  h.chassis_ok = false;
  h.run(40);  // seen, then lost: a fault even in IDLE
  EXPECT_EQ(h.out.state, ControllerState::kFault);
  EXPECT_EQ(h.out.fault, FaultReason::kChassisFeedbackLost);
}

}  // namespace
}  // namespace orchard::firmware
