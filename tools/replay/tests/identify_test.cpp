#include "tools/replay/identify.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "tools/sim/vehicle_plant.hpp"

namespace orchard::replay {
namespace {

/// Piecewise-constant random command, changing every `hold_s`.
std::vector<double> random_steps(std::mt19937_64& rng, std::size_t n, double dt, double hold_s,
                                 double lo, double hi) {
  std::uniform_real_distribution<double> u(lo, hi);
  std::vector<double> out(n);
  double value = u(rng), next_change = hold_s;
  for (std::size_t k = 0; k < n; ++k) {
    if (static_cast<double>(k) * dt >= next_change) value = u(rng), next_change += hold_s;
    out[k] = value;
  }
  return out;
}

TEST(FitFirstOrderDelay, RecoversAKnownModelUnderNoise) {
  // Reference: the exact discretisation of tau y' + y = g u(t - d), simulated at 1 ms and
  // sampled at 50 Hz with 1 cm/s noise.
  const double d = 0.06, tau = 0.15, g = 0.95, dt_fine = 0.001;
  std::mt19937_64 rng(7);
  const std::size_t n = 60'000;
  const std::vector<double> u_fine = random_steps(rng, n, dt_fine, 1.0, -1.0, 1.0);
  std::vector<double> ut, u, yt, y;
  std::normal_distribution<double> noise(0.0, 0.01);
  double state = 0.0;
  const auto delay_steps = static_cast<std::size_t>(d / dt_fine);
  for (std::size_t k = 0; k < n; ++k) {
    const double in = k >= delay_steps ? u_fine[k - delay_steps] : 0.0;
    state = in + (state - in) * std::exp(-dt_fine / tau);
    if (k % 20 == 0) ut.push_back(k * dt_fine), u.push_back(u_fine[k]);
    if (k % 20 == 10) yt.push_back((k + 1) * dt_fine), y.push_back(g * state + noise(rng));
  }
  const LagFit fit = fit_first_order_delay(ut, u, yt, y, {});
  ASSERT_TRUE(fit.ok) << fit.message;
  EXPECT_NEAR(fit.delay_s, d, 0.1 * d);
  EXPECT_NEAR(fit.lag_s, tau, 0.1 * tau);
  EXPECT_NEAR(fit.gain, g, 0.02);
  EXPECT_GT(fit.r2, 0.99);
  EXPECT_NEAR(fit.rmse, 0.01, 0.003);  // what is left is the noise
}

TEST(FitFirstOrderDelay, ConstantCommandIsReportedNotFitted) {
  std::vector<double> t, v;
  for (int i = 0; i < 100; ++i) t.push_back(0.02 * i), v.push_back(0.5);
  const LagFit fit = fit_first_order_delay(t, v, t, v, {});
  EXPECT_FALSE(fit.ok);
  EXPECT_NE(fit.message.find("never changes"), std::string::npos);
}

/// Drives the simulator's plant with varied commands at 50 Hz, recording what the log would
/// hold: DRIVE_CMD, CHASSIS_STATE (track motion) and SIM_TRUTH.
RunLog drive_plant(const sim::VehiclePlantConfig& config, double duration_s) {
  sim::VehiclePlant plant(config);
  std::mt19937_64 rng(11);
  const double dt = 0.02;
  const auto n = static_cast<std::size_t>(duration_s / dt);
  const auto v = random_steps(rng, n, dt, 2.0, 0.3, 1.2);
  const auto w = random_steps(rng, n, dt, 1.3, -0.9, 0.9);
  RunLog run;
  for (std::size_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * dt;
    plant.command(v[k], w[k]);
    run.drive.push_back({t, static_cast<int64_t>(k), v[k], w[k], true, 1});
    plant.step(dt);
    const sim::PlantState& s = plant.state();
    run.chassis.push_back({s.t_s, plant.measured_v_mps(), plant.measured_omega_radps(),
                           s.odom_left_m, s.odom_right_m});
    run.truth.push_back({s.t_s, s.pose.x_m, s.pose.y_m, s.pose.yaw_rad, s.v_mps,
                         s.omega_radps});
  }
  return run;
}

TEST(IdentifyPlant, RecoversTheSimulatorsLagDelayAndSlipWithinTenPercent) {
  sim::VehiclePlantConfig truth;  // grass: slip, ICR expansion, roughness
  truth.speed_lag_s = 0.12;
  truth.yaw_rate_lag_s = 0.08;
  truth.delay_s = 0.06;
  truth.seed = 5;
  const RunLog run = drive_plant(truth, 120.0);
  const PlantIdentification id = identify_plant(run, {});
  ASSERT_TRUE(id.ok()) << id.speed.message << " / " << id.yaw_rate.message;
  EXPECT_NEAR(id.speed.lag_s, truth.speed_lag_s, 0.1 * truth.speed_lag_s);
  EXPECT_NEAR(id.yaw_rate.lag_s, truth.yaw_rate_lag_s, 0.1 * truth.yaw_rate_lag_s);
  EXPECT_NEAR(id.speed.delay_s, truth.delay_s, 0.1 * truth.delay_s);
  EXPECT_NEAR(id.yaw_rate.delay_s, truth.delay_s, 0.1 * truth.delay_s);
  EXPECT_NEAR(id.speed.rate_limit, truth.max_accel_mps2, 0.1 * truth.max_accel_mps2);
  EXPECT_NEAR(id.yaw_rate.rate_limit, truth.max_yaw_accel_radps2,
              0.1 * truth.max_yaw_accel_radps2);
  EXPECT_GT(id.speed.r2, 0.99);
  ASSERT_TRUE(id.slip.ok) << id.slip.message;
  EXPECT_EQ(id.slip.ground_source, "SIM_TRUTH");
  const sim::SurfaceConfig& s = truth.surface;
  EXPECT_NEAR(id.slip.longitudinal_slip, s.longitudinal_slip, 0.1 * s.longitudinal_slip);
  EXPECT_NEAR(id.slip.icr_expansion_base, s.icr_expansion_base, 0.1 * s.icr_expansion_base);
  EXPECT_NEAR(id.slip.icr_expansion_per_radps, s.icr_expansion_per_radps,
              0.1 * s.icr_expansion_per_radps);
  EXPECT_NEAR(id.slip.sideslip_gain_s, s.sideslip_gain_s, 0.2 * s.sideslip_gain_s);
  EXPECT_NEAR(id.slip.time_offset_s, 0.0, 0.003);

  const sim::VehiclePlantConfig back = to_plant_config(id, sim::VehiclePlantConfig{});
  EXPECT_NEAR(back.speed_lag_s, truth.speed_lag_s, 0.1 * truth.speed_lag_s);
  EXPECT_NEAR(back.surface.icr_expansion_per_radps, s.icr_expansion_per_radps, 0.03);
}

TEST(IdentifyPlant, NamesWhatIsMissing) {
  RunLog run;
  const PlantIdentification id = identify_plant(run, {});
  EXPECT_FALSE(id.ok());
  EXPECT_NE(id.speed.message.find("DRIVE_CMD"), std::string::npos);
  EXPECT_FALSE(id.slip.ok);
  EXPECT_NE(id.slip.message.find("CHASSIS_STATE"), std::string::npos);
}

}  // namespace
}  // namespace orchard::replay
