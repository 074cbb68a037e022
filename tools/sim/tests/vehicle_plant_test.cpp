#include "tools/sim/vehicle_plant.hpp"

#include <gtest/gtest.h>

#include <cmath>

using orchard::sim::surface_preset;
using orchard::sim::VehiclePlant;
using orchard::sim::VehiclePlantConfig;

namespace {

// A plant without slip, lag, delay or limits: exact unicycle kinematics.
VehiclePlantConfig ideal() {
  VehiclePlantConfig c;
  c.surface = surface_preset("ideal");
  c.speed_lag_s = c.yaw_rate_lag_s = c.delay_s = 0.0;
  c.max_accel_mps2 = c.max_yaw_accel_radps2 = 1e6;
  return c;
}

void run(VehiclePlant& p, double v, double w, double t_s, double dt_s = 0.01) {
  const int n = static_cast<int>(std::round(t_s / dt_s));
  for (int i = 0; i < n; ++i) {
    p.command(v, w);
    p.step(dt_s);
  }
}

TEST(VehiclePlant, StraightLineAtCommandedSpeed) {
  VehiclePlant p(ideal());
  run(p, 0.8, 0.0, 5.0);
  EXPECT_NEAR(p.state().pose.x_m, 4.0, 1e-9);
  EXPECT_NEAR(p.state().pose.y_m, 0.0, 1e-12);
  EXPECT_NEAR(p.state().odom_left_m, 4.0, 1e-9);
}

TEST(VehiclePlant, ConstantTwistDrivesTheAnalyticCircle) {
  VehiclePlant p(ideal());
  const double v = 1.0, w = 0.5, t = 3.0;
  run(p, v, w, t);
  // x = R sin(wt), y = R (1 - cos(wt)), R = v / w.
  const double r = v / w;
  EXPECT_NEAR(p.state().pose.x_m, r * std::sin(w * t), 1e-6);
  EXPECT_NEAR(p.state().pose.y_m, r * (1.0 - std::cos(w * t)), 1e-6);
  EXPECT_NEAR(p.state().pose.yaw_rad, w * t, 1e-9);
  // Track odometry differs by the track width times the turned angle.
  EXPECT_NEAR(p.state().odom_right_m - p.state().odom_left_m, w * t * p.config().track_width_m, 1e-9);
}

TEST(VehiclePlant, PureDelayHoldsTheVehicleStill) {
  VehiclePlantConfig c = ideal();
  c.delay_s = 0.2;
  VehiclePlant p(c);
  run(p, 1.0, 0.0, 0.19, 0.001);
  EXPECT_NEAR(p.state().pose.x_m, 0.0, 1e-12);
  run(p, 1.0, 0.0, 0.31, 0.001);
  EXPECT_NEAR(p.state().pose.x_m, 0.3, 2e-3);  // moving for 0.5 - 0.2 s
}

TEST(VehiclePlant, FirstOrderLagReaches63PercentAfterOneTimeConstant) {
  VehiclePlantConfig c = ideal();
  c.speed_lag_s = 0.25;
  VehiclePlant p(c);
  run(p, 1.0, 0.0, 0.25, 0.001);
  EXPECT_NEAR(p.state().v_mps, 1.0 - std::exp(-1.0), 5e-3);
  run(p, 1.0, 0.0, 2.0, 0.001);
  EXPECT_NEAR(p.state().v_mps, 1.0, 1e-3);
}

TEST(VehiclePlant, AccelerationAndSpeedLimits) {
  VehiclePlantConfig c = ideal();
  c.max_accel_mps2 = 0.5;
  c.max_speed_mps = 1.2;
  VehiclePlant p(c);
  run(p, 5.0, 0.0, 1.0, 0.001);
  EXPECT_NEAR(p.state().v_mps, 0.5, 1e-3);
  run(p, 5.0, 0.0, 5.0, 0.001);
  EXPECT_NEAR(p.state().v_mps, 1.2, 1e-9);
  EXPECT_DOUBLE_EQ(p.state().cmd_v_mps, 1.2);
}

TEST(VehiclePlant, SlipSlowsTheTurnMoreAtHigherTurnRates) {
  VehiclePlantConfig c = ideal();
  c.surface = surface_preset("grass");
  c.surface.roughness_lateral_sigma_mps = c.surface.roughness_yaw_rate_sigma_radps = 0.0;
  const auto ratio = [&](double w) {
    VehiclePlant p(c);
    run(p, 1.0, w, 2.0);
    // Encoders see the commanded turn; the body turns by 1 / (alpha0 + k |w|) of it.
    EXPECT_NEAR(p.measured_omega_radps(), w, 1e-9);
    EXPECT_NEAR(p.state().omega_radps,
                w / (c.surface.icr_expansion_base + c.surface.icr_expansion_per_radps * w), 1e-9);
    EXPECT_LT(p.state().v_lateral_mps, 0.0);  // slides outwards in a left turn
    return p.state().omega_radps / w;
  };
  EXPECT_GT(ratio(0.2), ratio(1.0));
}

TEST(VehiclePlant, DeterministicForASeed) {
  VehiclePlantConfig c;
  c.surface = surface_preset("loose_soil");
  VehiclePlant a(c), b(c);
  c.seed = 99;
  VehiclePlant other(c);
  run(a, 1.0, 0.3, 4.0);
  run(b, 1.0, 0.3, 4.0);
  run(other, 1.0, 0.3, 4.0);
  EXPECT_EQ(a.state().pose.x_m, b.state().pose.x_m);
  EXPECT_EQ(a.state().pose.yaw_rad, b.state().pose.yaw_rad);
  EXPECT_NE(a.state().pose.yaw_rad, other.state().pose.yaw_rad);
}

TEST(VehiclePlant, BrakeStopsAtOnce) {
  VehiclePlant p(ideal());
  run(p, 1.0, 0.0, 1.0);
  p.brake();
  const double x = p.state().pose.x_m;
  p.step(0.5);
  EXPECT_DOUBLE_EQ(p.state().pose.x_m, x);
  EXPECT_DOUBLE_EQ(p.state().v_mps, 0.0);
}

TEST(VehiclePlant, RejectsBadConfig) {
  VehiclePlantConfig c;
  c.track_width_m = 0.0;
  EXPECT_THROW(VehiclePlant{c}, std::invalid_argument);
  c = {};
  c.surface.icr_expansion_base = 0.9;
  EXPECT_THROW(VehiclePlant{c}, std::invalid_argument);
  EXPECT_THROW(surface_preset("ice"), std::invalid_argument);
  VehiclePlant p{VehiclePlantConfig{}};
  EXPECT_THROW(p.step(0.0), std::invalid_argument);
}

}  // namespace
