// Closed-loop properties of pure pursuit with its integral term on a straight path, against a
// plant with the chassis' first-order lag and pure delay (independent of tools/sim).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "firmware_host/core/pure_pursuit.hpp"
#include "firmware_host/core/tests/lagged_unicycle.hpp"

namespace orchard::firmware {
namespace {

using common::Path;
using common::Se2;

Path straight(double length_m) {
  std::vector<Eigen::Vector2d> pts;
  for (double x = 0.0; x <= length_m + 1e-9; x += 0.05) pts.emplace_back(x, 0.0);
  return Path::from_points(pts, 1.0);
}

struct LoopTrace {
  std::vector<double> x_m, e_m;  ///< true position along and across the path
};

/// Pure pursuit at `rate_hz` on testing::LaggedUnicycle (lag 0.1 s, delay 0.04 s) starting
/// `e0_m` off a straight, with a constant sideways drift.
LoopTrace run(const PurePursuitConfig& cfg, double rate_hz, double e0_m, double drift_mps) {
  const Path path = straight(60.0);
  PurePursuit pp(cfg);
  testing::LaggedUnicycleConfig plant_cfg;
  plant_cfg.drift_mps = drift_mps;
  testing::LaggedUnicycle plant(plant_cfg, Se2{0.0, e0_m, 0.0});
  const double v = plant.v_mps();
  LoopTrace tr;
  while (plant.pose().x_m < 55.0) {
    const PurePursuitResult r = pp.step(path, plant.pose(), v, 1.0 / rate_hz);
    plant.advance(v * r.curvature_radpm + r.omega_correction_radps, 1.0 / rate_hz);
    tr.x_m.push_back(plant.pose().x_m);
    tr.e_m.push_back(plant.pose().y_m);
  }
  return tr;
}

/// Peak-to-peak of e over x in [from, to] [m].
double peak_to_peak(const LoopTrace& tr, double from_m, double to_m) {
  double lo = 1e9, hi = -1e9;
  for (std::size_t i = 0; i < tr.x_m.size(); ++i) {
    if (tr.x_m[i] < from_m || tr.x_m[i] > to_m) continue;
    lo = std::min(lo, tr.e_m[i]);
    hi = std::max(hi, tr.e_m[i]);
  }
  return hi - lo;
}

double mean_abs(const LoopTrace& tr, double from_m, double to_m) {
  double sum = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < tr.x_m.size(); ++i) {
    if (tr.x_m[i] < from_m || tr.x_m[i] > to_m) continue;
    sum += std::abs(tr.e_m[i]);
    ++n;
  }
  return sum / n;
}

/// The integral on the look-ahead point, no reset on crossings (the well-posed form).
PurePursuitConfig shifted() {
  PurePursuitConfig c;
  c.integral_on_lookahead = true;
  c.integral_reset_on_crossing = false;
  return c;
}

/// The paper's literal omega -= Ki * integral(e), no reset on crossings.
PurePursuitConfig literal() {
  PurePursuitConfig c;
  c.integral_on_lookahead = false;
  c.integral_reset_on_crossing = false;
  return c;
}

class PurePursuitLoop : public ::testing::TestWithParam<double> {};

// With the paper's gains (Ld0 = 1, Kv = 1, Ki = 0.5 at 1 m/s) the integral on the look-ahead
// point lets an initial offset decay, and the oscillation dies out.
TEST_P(PurePursuitLoop, OffsetDecaysWithoutSustainedOscillation) {
  const LoopTrace tr = run(shifted(), GetParam(), 0.05, 0.0);
  EXPECT_LT(peak_to_peak(tr, 40.0, 55.0), 0.002);
  EXPECT_LT(mean_abs(tr, 40.0, 55.0), 0.001);
}

// A constant cross-slope drift leaves pure pursuit alone with e = Ld d / v (4 cm here); the
// integral removes it, and the loop settles without a limit cycle.
TEST_P(PurePursuitLoop, IntegralRemovesDriftOffset) {
  const double drift = 0.02;
  PurePursuitConfig no_i;
  no_i.integral_gain = 0.0;
  const LoopTrace plain = run(no_i, GetParam(), 0.0, drift);
  EXPECT_NEAR(mean_abs(plain, 40.0, 55.0), 2.0 * drift / 1.0, 0.005);  // Ld = 2 m
  const LoopTrace with_i = run(shifted(), GetParam(), 0.0, drift);
  EXPECT_LT(mean_abs(with_i, 40.0, 55.0), 0.003);
  EXPECT_LT(peak_to_peak(with_i, 40.0, 55.0), 0.004);
}

// The paper's literal omega -= Ki * integral(e) at Ki = 0.5 sits on its stability boundary
// (Ki < 4 v^2 / Ld^3 = 0.5): with lag and delay the same start keeps weaving, far more than
// the look-ahead form.
TEST_P(PurePursuitLoop, LiteralOmegaIntegralWeavesAtThePapersGain) {
  const LoopTrace weave = run(literal(), GetParam(), 0.05, 0.0);
  const LoopTrace calm = run(shifted(), GetParam(), 0.05, 0.0);
  EXPECT_GT(peak_to_peak(weave, 40.0, 55.0), 5.0 * peak_to_peak(calm, 40.0, 55.0));
}

// The default (literal law, integral emptied on crossings) stays bounded: the reset turns the
// boundary-stable loop's weave into a decaying one.
TEST_P(PurePursuitLoop, DefaultResetOnCrossingBoundsTheWeave) {
  const LoopTrace tr = run(PurePursuitConfig{}, GetParam(), 0.05, 0.0);
  const LoopTrace weave = run(literal(), GetParam(), 0.05, 0.0);
  EXPECT_LT(peak_to_peak(tr, 40.0, 55.0), 0.5 * peak_to_peak(weave, 40.0, 55.0));
  EXPECT_LT(mean_abs(tr, 40.0, 55.0), 0.005);
}

INSTANTIATE_TEST_SUITE_P(Rates, PurePursuitLoop, ::testing::Values(10.0, 50.0));

TEST(PurePursuit, LeakyIntegralTendsToErrorOverLeak) {
  PurePursuitConfig cfg;
  cfg.integral_leak_per_s = 0.5;
  cfg.integral_limit_m_s = 10.0;
  PurePursuit pp(cfg);
  const Path path = straight(20.0);
  PurePursuitResult r;
  for (int i = 0; i < 20; ++i) r = pp.step(path, Se2{5.0, 0.05, 0.0}, 1.0, 0.1);
  // I(t) = (e / leak) (1 - exp(-leak t)) exactly for constant e.
  EXPECT_NEAR(r.integral_m_s, 0.05 / 0.5 * (1.0 - std::exp(-0.5 * 2.0)), 1e-12);
}

}  // namespace
}  // namespace orchard::firmware
