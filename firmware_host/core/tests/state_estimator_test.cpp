// The state estimator on synthetic motion (no simulator): latency compensation is exact for a
// known motion, slip is estimated, bad and stale inputs are counted and ignored, outliers are
// gated, and the covariance grows without measurements.
#include "firmware_host/core/state_estimator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <utility>

namespace orchard::firmware {
namespace {

constexpr int64_t kMs = 1'000'000;
constexpr int64_t kUtc0Us = 1'765'540'800'000'000;

/// A robot driving east at v with the tracks reporting v / kv; RTK (noise-free) at 20 Hz,
/// delivered `latency_ms` after its epoch; odometry every 20 ms cycle.
struct Drive {
  StateEstimatorConfig cfg;
  AntennaConfig antenna{-0.5, 0.0, 0.0};
  double v = 1.0, kv = 1.0, omega = 0.0;
  int latency_ms = 20;
  int jitter_ms = 0;  ///< extra latency of every second and third epoch: 1x, 2x this

  struct Truth {
    double x, y, yaw;
  };
  Truth at(double t) const {
    if (omega == 0.0) return {v * t, 0.0, 0.0};
    const double r = v / omega;
    return {r * std::sin(omega * t), r * (1.0 - std::cos(omega * t)), omega * t};
  }

  StateEstimator run(double seconds) {
    StateEstimator est(cfg, antenna);
    for (int64_t ms = 0; ms <= static_cast<int64_t>(seconds * 1000); ms += 20) {
      const int64_t now = 1000 * kMs + ms * kMs;
      est.predict(now, {v / kv, omega, true});  // the track view of the motion
      const int extra = static_cast<int>((ms / 50) % 3) * jitter_ms;
      if (ms % 50 == 0 && ms >= latency_ms + extra) {
        const int64_t epoch_ms = ms - latency_ms - extra;
        const Truth tr = at(epoch_ms * 1e-3);
        PositionMeasurement p;
        p.receive_time_ns = now;
        p.epoch_utime_us = kUtc0Us + epoch_ms * 1000;
        p.east_m = tr.x - 0.5 * std::cos(tr.yaw);
        p.north_m = tr.y - 0.5 * std::sin(tr.yaw);
        p.quality = 4;
        est.update_position(p);
        est.update_heading({now, p.epoch_utime_us, 90.0 - tr.yaw * 180.0 / M_PI});
      }
    }
    return est;
  }
};

TEST(StateEstimator, InitialisesFromAPositionAndAHeading) {
  StateEstimator est({}, {-0.5, 0.0, 0.0});
  est.predict(1000 * kMs, {0.0, 0.0, true});
  EXPECT_FALSE(est.estimate().valid);
  est.update_position({1000 * kMs, 0, 10.0, 5.0, 4, false, 0.0, 0.0});
  EXPECT_FALSE(est.estimate().valid);
  est.update_heading({1000 * kMs, 0, 0.0});  // north
  const StateEstimate e = est.estimate();
  ASSERT_TRUE(e.valid);
  EXPECT_NEAR(e.T_map_base.yaw_rad, M_PI / 2, 1e-12);
  EXPECT_NEAR(e.T_map_base.x_m, 10.0, 1e-12);
  EXPECT_NEAR(e.T_map_base.y_m, 5.5, 1e-12);  // the antenna is 0.5 m behind the base
}

TEST(StateEstimator, CompensatesTheLatencyFromTheEpochTime) {
  // The same noise-free drive with the fixes 20 ms late plus 0, 30 or 60 ms of jitter: the
  // jitter is measured from the epoch times (the least-delayed epoch sets the clock offset),
  // the 20 ms floor is the configured gnss_min_latency_s; also a 200 ms floor configured.
  for (auto [latency, jitter] : {std::pair{20, 0}, std::pair{20, 30}, std::pair{200, 0}}) {
    Drive d;
    d.latency_ms = latency;
    d.jitter_ms = jitter;
    d.cfg.gnss_min_latency_s = latency * 1e-3;
    d.omega = 0.3;
    const StateEstimator est = d.run(10.0);
    const Drive::Truth tr = d.at(10.0);
    const StateEstimate e = est.estimate();
    EXPECT_NEAR(e.T_map_base.x_m, tr.x, 0.003) << latency << " " << jitter << " rej " << est.counters().heading_rejected << " " << est.counters().position_rejected << " stale " << est.counters().stale_measurements;
    EXPECT_NEAR(e.T_map_base.y_m, tr.y, 0.003) << latency;
    EXPECT_NEAR(e.T_map_base.yaw_rad, common::wrap_angle(tr.yaw), 0.002) << latency;
    EXPECT_GE(e.latency_s, latency * 1e-3 - 1e-9);
    EXPECT_LE(e.latency_s, latency * 1e-3 + 2 * jitter * 1e-3 + 1e-9);
  }
}

TEST(StateEstimator, EstimatesTheLongitudinalSlip) {
  Drive d;
  d.kv = 0.9;  // the tracks report 1.11 m/s for a true 1 m/s
  const StateEstimate e = d.run(30.0).estimate();
  EXPECT_NEAR(e.speed_ratio, 0.9, 0.01);
  EXPECT_NEAR(e.v_mps, 1.0, 0.01);
}

TEST(StateEstimator, CountsAndIgnoresBadStaleAndOutlyingMeasurements) {
  Drive d;
  StateEstimator est = d.run(2.0);
  const StateEstimate before = est.estimate();
  const int64_t now = 1000 * kMs + 2000 * kMs;
  PositionMeasurement nan_fix{now, kUtc0Us + 1'990'000, std::nan(""), 0.0, 4, false, 0, 0};
  EXPECT_FALSE(est.update_position(nan_fix));
  EXPECT_EQ(est.counters().bad_inputs, 1);
  PositionMeasurement old{now, kUtc0Us + 500'000, 0.0, 0.0, 4, false, 0, 0};
  EXPECT_FALSE(est.update_position(old));  // older than the last epoch applied
  EXPECT_EQ(est.counters().stale_measurements, 1);
  est.predict(now + 50 * kMs, {1.0, 0.0, true});  // the next epoch, 20 ms late as usual
  PositionMeasurement jump{now + 50 * kMs, kUtc0Us + 2'030'000, before.T_map_base.x_m + 5.0,
                           0.0, 4, false, 0, 0};
  EXPECT_FALSE(est.update_position(jump));
  EXPECT_EQ(est.counters().position_rejected, 1) << est.counters().stale_measurements;
  EXPECT_NEAR(est.estimate().T_map_base.x_m, before.T_map_base.x_m + 0.05, 0.005);
  est.predict(now + 70 * kMs, {std::nan(""), 0.0, true});
  EXPECT_EQ(est.counters().bad_inputs, 2);
  EXPECT_TRUE(std::isfinite(est.estimate().T_map_base.x_m));
}

TEST(StateEstimator, CovarianceGrowsWithoutMeasurementsFasterOnTheCommand) {
  Drive d;
  StateEstimator odo = d.run(5.0), cmd = d.run(5.0);
  const double s0 = odo.estimate().position_sigma_m;
  int64_t t = 1000 * kMs + 5000 * kMs;
  for (int i = 0; i < 50; ++i) {
    t += 20 * kMs;
    odo.predict(t, {1.0, 0.0, true});
    cmd.predict(t, {1.0, 0.0, false});
  }
  EXPECT_GT(odo.estimate().position_sigma_m, s0);
  EXPECT_GT(cmd.estimate().position_sigma_m, 2.0 * odo.estimate().position_sigma_m);
  EXPECT_GT(cmd.estimate().heading_sigma_rad, odo.estimate().heading_sigma_rad);
}

}  // namespace
}  // namespace orchard::firmware
