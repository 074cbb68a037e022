// The lateral LQR: the solved gains stabilise the discretised error model at every scheduled
// speed (closed-loop eigenvalues inside the unit circle), the Riccati solution is optimal
// against perturbed gains, and on a straight the loop settles an offset against a lag + delay
// unicycle with a cross-slope drift.
#include "firmware_host/core/lateral_lqr.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <vector>

#include "firmware_host/core/tests/lagged_unicycle.hpp"

namespace orchard::firmware {
namespace {

// The same model the design uses, discretised by small Euler steps (independent of expm).
void model(const LateralLqrConfig& c, double v, Eigen::Matrix4d& A, Eigen::Vector4d& B) {
  const double tau = c.actuator_lag_s + c.actuator_delay_s;
  Eigen::Matrix4d Ac = Eigen::Matrix4d::Zero();
  Ac(0, 1) = 1.0;
  Ac(1, 2) = v;
  Ac(2, 3) = 1.0;
  Ac(3, 3) = -1.0 / tau;
  const Eigen::Vector4d Bc{0.0, 0.0, 0.0, 1.0 / tau};
  const int n = 2000;
  const double h = c.period_s / n;
  A = Eigen::Matrix4d::Identity();
  B = Eigen::Vector4d::Zero();
  for (int i = 0; i < n; ++i) {
    B = B + h * (Ac * B + Bc);
    A = A + h * Ac * A;
  }
}

double cost(const Eigen::Matrix4d& A, const Eigen::Vector4d& B, const Eigen::RowVector4d& K,
            const LateralLqrConfig& c) {
  const Eigen::Vector4d q{c.weight_integral, c.weight_lateral, c.weight_heading, 0.0};
  Eigen::Vector4d x{0.0, 0.1, 0.0, 0.0};
  double j = 0.0;
  for (int i = 0; i < 20000; ++i) {
    const double u = -K.dot(x);
    j += x.dot(q.asDiagonal() * x) + c.weight_omega * u * u;
    x = A * x + B * u;
  }
  return j;
}

TEST(LateralLqr, GainsStabiliseTheErrorModelAtEveryScheduledSpeed) {
  LateralLqrConfig c;
  for (double v : {0.2, 0.5, 1.0, 1.5, 2.0}) {
    const LqrGain g = solve_lateral_lqr(c, v);
    Eigen::Matrix4d A;
    Eigen::Vector4d B;
    model(c, v, A, B);
    const Eigen::RowVector4d K{g.k_integral, g.k_lateral, g.k_heading, g.k_omega};
    const Eigen::Matrix4d Acl = A - B * K;
    const auto eig = Acl.eigenvalues();
    for (int i = 0; i < 4; ++i) EXPECT_LT(std::abs(eig[i]), 1.0) << "v " << v;
    EXPECT_GT(g.k_lateral, 0.0);
    EXPECT_GT(g.k_heading, 0.0);
    // Optimal: perturbing any gain by +-10 % does not lower the quadratic cost.
    const double j = cost(A, B, K, c);
    for (int k = 0; k < 4; ++k) {
      for (double f : {0.9, 1.1}) {
        Eigen::RowVector4d Kp = K;
        Kp[k] *= f;
        EXPECT_GE(cost(A, B, Kp, c), j * (1.0 - 1e-6)) << "v " << v << " gain " << k;
      }
    }
  }
}

TEST(LateralLqr, InterpolatesTheScheduleAndRejectsBadConfig) {
  LateralLqr lqr;
  const LqrGain lo = lqr.gain_for(0.0), at = lqr.gain_for(0.2);
  EXPECT_DOUBLE_EQ(lo.k_lateral, at.k_lateral);  // below the schedule: its first entry
  const LqrGain mid = lqr.gain_for(1.0), ref = solve_lateral_lqr({}, 1.0);
  EXPECT_NEAR(mid.k_lateral, ref.k_lateral, 0.02 * ref.k_lateral);
  LateralLqrConfig bad;
  bad.weight_omega = 0.0;
  EXPECT_THROW(LateralLqr{bad}, std::invalid_argument);
  bad = {};
  bad.period_s = std::nan("");
  EXPECT_THROW(LateralLqr{bad}, std::invalid_argument);
}

TEST(LateralLqr, SettlesAnOffsetAgainstACrossSlopeDrift) {
  std::vector<Eigen::Vector2d> pts;
  for (double x = 0.0; x <= 60.0; x += 0.05) pts.emplace_back(x, 0.0);
  const common::Path path = common::Path::from_points(pts, 1.0);
  LateralLqr lqr;
  testing::LaggedUnicycleConfig plant_cfg;
  plant_cfg.drift_mps = 0.02;
  testing::LaggedUnicycle plant(plant_cfg, {0.0, 0.2, 0.0});
  const double v = plant.v_mps();
  double max_late = 0.0;
  while (plant.pose().x_m < 55.0) {
    const PurePursuitResult r = lqr.step(path, plant.pose(), v, plant.omega_radps(), 0.02);
    plant.advance(v * r.curvature_radpm + r.omega_correction_radps, 0.02);
    if (plant.pose().x_m > 30.0) max_late = std::max(max_late, std::abs(plant.pose().y_m));
  }
  EXPECT_LT(max_late, 0.002);  // the integral removes the drift's offset
}

}  // namespace
}  // namespace orchard::firmware
