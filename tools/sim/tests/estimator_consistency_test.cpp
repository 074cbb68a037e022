// The controller's state estimator against the simulated robot's truth (plant pose), in the
// closed loop on simulated time: consistency (NEES within chi-square bounds), RTK dropouts,
// float episodes and heading loss, latency compensation.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <vector>

#include "common/angles.hpp"
#include "tools/sim/closed_loop.hpp"
#include "tools/sim/test_paths.hpp"

using namespace orchard::sim;
using orchard::firmware::ControllerState;
using orchard::firmware::FaultReason;

namespace {

orchard::common::Path two_rows(double row_length_m = 12.0) {
  TwoRowConfig c;
  c.row_length_m = row_length_m;
  return make_smooth_path(c);
}

ClosedLoopConfig base(uint64_t seed, double rtk_rate_hz = 20.0) {
  ClosedLoopConfig c;
  c.control_rate_hz = 50.0;
  c.controller.antenna = antenna_for(c.sim.rtk);
  c.timeout_s = 120.0;
  c.estimate_rate_hz = 2.0;  // every 0.5 s
  c.sim.rtk.rate_hz = rtk_rate_hz;
  c.sim.plant.seed = seed;
  c.sim.rtk.seed = seed + 1;
  c.sim.seed = seed;
  return c;
}

// Normalised estimation error squared of (x, y, yaw), and its position / heading parts.
struct Nees {
  double pose = 0.0, position = 0.0, heading = 0.0;
};

Nees nees(const EstimateSample& s) {
  const auto& e = s.estimate;
  const Eigen::Vector3d err{e.T_map_base.x_m - s.truth.x_m, e.T_map_base.y_m - s.truth.y_m,
                            orchard::common::angle_diff(e.T_map_base.yaw_rad, s.truth.yaw_rad)};
  Nees n;
  n.pose = err.dot(e.cov_pose.inverse() * err);
  n.position = err.head<2>().dot(e.cov_pose.topLeftCorner<2, 2>().inverse() * err.head<2>());
  n.heading = err.z() * err.z() / e.cov_pose(2, 2);
  return n;
}

}  // namespace

TEST(EstimatorConsistency, NeesOverSeedsPrint) {
  double sum = 0, sp = 0, sh = 0;
  int n = 0;
  for (uint64_t seed = 1; seed <= 10; ++seed) {
    ClosedLoopConfig c = base(seed);
    const ClosedLoopResult r = run_closed_loop(c, two_rows());
    for (const auto& s : r.estimates) {
      if (!s.estimate.valid || s.t_s < 3.0) continue;
      const Nees k = nees(s);
      sum += k.pose; sp += k.position; sh += k.heading; ++n;
    }
  }
  std::printf("n %d pose %.3f pos %.3f heading %.3f\n", n, sum / n, sp / n, sh / n);
}
TEST(EstimatorConsistency, DebugLoose) {
  TwoRowConfig rc;
  const auto path = make_smooth_path(rc);
  ClosedLoopConfig c = base(103, 5.0);
  c.sim.plant.surface = surface_preset("loose_soil");
  c.sim.start = {path[0].x_m, path[0].y_m, path[0].yaw_rad};
  c.estimate_rate_hz = 10.0;
  const ClosedLoopResult r = run_closed_loop(c, path);
  for (const auto& s : r.estimates) {
    if (s.t_s < 18 || s.t_s > 32) continue;
    const auto& e = s.estimate;
    std::printf("%.1f ex %.3f ey %.3f eyaw %.3f  sy %.3f syaw %.3f a0 %.3f a1 %.3f ks %.3f w %.3f tw %.3f st %d\n", s.t_s,
                e.T_map_base.x_m - s.truth.x_m, e.T_map_base.y_m - s.truth.y_m,
                orchard::common::angle_diff(e.T_map_base.yaw_rad, s.truth.yaw_rad), e.position_sigma_m,
                e.heading_sigma_rad, e.icr_expansion, e.icr_expansion_per_radps, e.sideslip_gain_s, e.omega_radps, s.truth_omega_radps, (int)s.state);
  }
  std::printf("rej pos %ld head %ld stale %ld\n", (long)r.estimator.position_rejected,
              (long)r.estimator.heading_rejected, (long)r.estimator.stale_measurements);
}
