// The controller's state estimator against the simulated robot's truth (plant pose), in the
// closed loop on simulated time: consistency (NEES within chi-square bounds), RTK dropouts,
// float episodes and heading loss, latency compensation.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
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

// Mean NEES over the samples of several runs against the chi-square bounds. Samples inside one
// run are correlated (the RTK error has a 2 s correlation time), so the bounds use one
// independent sample per 2 s of each run, a conservative count.
struct NeesStats {
  double pose = 0.0, position = 0.0, heading = 0.0;
  int samples = 0;
  double effective = 0.0;
};

NeesStats nees_over_seeds(const char* surface, double rtk_rate_hz, int seeds) {
  NeesStats st;
  double seconds = 0.0;
  for (int k = 0; k < seeds; ++k) {
    ClosedLoopConfig c = base(static_cast<uint64_t>(11 + k), rtk_rate_hz);
    c.sim.plant.surface = surface_preset(surface);
    const ClosedLoopResult r = run_closed_loop(c, two_rows());
    double first = -1.0, last = 0.0;
    for (const auto& s : r.estimates) {
      if (!s.estimate.valid || s.t_s < 3.0) continue;  // after the initial convergence
      const Nees n = nees(s);
      st.pose += n.pose;
      st.position += n.position;
      st.heading += n.heading;
      ++st.samples;
      if (first < 0.0) first = s.t_s;
      last = s.t_s;
    }
    seconds += last - first;
  }
  st.pose /= st.samples;
  st.position /= st.samples;
  st.heading /= st.samples;
  st.effective = seconds / 2.0;
  return st;
}

// Two-sided 95% bounds of the mean of n chi-square(dof) samples (normal approximation).
std::pair<double, double> chi2_mean_bounds(double dof, double n) {
  const double half = 1.96 * std::sqrt(2.0 * dof * n) / n;
  return {dof - half, dof + half};
}

// Runs the two rows with one `event` (parse_event's KIND@START+DURATION) set in `c`; the run
// is to reach the end.
ClosedLoopResult run_to_the_end_with(ClosedLoopConfig& c, const std::string& event) {
  c.sim.events = {parse_event(event)};
  ClosedLoopResult r = run_closed_loop(c, two_rows());
  EXPECT_EQ(r.final_state, ControllerState::kFinished) << event;
  return r;
}

// Distance of the estimated position from the truth [m].
double position_error_m(const EstimateSample& s) {
  return std::hypot(s.estimate.T_map_base.x_m - s.truth.x_m,
                    s.estimate.T_map_base.y_m - s.truth.y_m);
}

// The smallest and largest of one of the estimate's sigmas over the samples with
// from_s < t < to_s (min infinite, max 0 when there are none).
struct SigmaRange {
  double min = std::numeric_limits<double>::infinity();
  double max = 0.0;
};

SigmaRange sigma_over(const ClosedLoopResult& r, double orchard::firmware::StateEstimate::*sigma,
                      double from_s, double to_s) {
  SigmaRange range;
  for (const auto& s : r.estimates) {
    if (s.t_s > from_s && s.t_s < to_s) {
      range.min = std::min(range.min, s.estimate.*sigma);
      range.max = std::max(range.max, s.estimate.*sigma);
    }
  }
  return range;
}

}  // namespace

TEST(EstimatorConsistency, PositionNeesWithinChiSquareBoundsHeadingNotOverconfident) {
  const NeesStats st = nees_over_seeds("grass", 20.0, 8);
  ASSERT_GT(st.samples, 300);
  const auto [lo2, hi2] = chi2_mean_bounds(2.0, st.effective);
  EXPECT_GT(st.position, lo2);
  EXPECT_LT(st.position, hi2);
  // The heading is modelled as a random walk per metre; the terrain's yaw rate is correlated
  // over 0.3 s, so over one RTK period the model is pessimistic: consistent or conservative,
  // never overconfident (what the safety checks rely on), and at most 4x in variance.
  const auto [lo1, hi1] = chi2_mean_bounds(1.0, st.effective);
  EXPECT_LT(st.heading, hi1);
  EXPECT_GT(st.heading, 0.25);
  EXPECT_LT(st.pose, chi2_mean_bounds(3.0, st.effective).second);
}

TEST(EstimatorConsistency, RtkDropoutRidesOnTheOdometryWithAGrowingSigma) {
  ClosedLoopConfig c = base(5);
  c.estimate_rate_hz = 50.0;
  const ClosedLoopResult r = run_to_the_end_with(c, "rtk_silence@8+1.5");  // < the 2 s backstop
  const auto sigma = &orchard::firmware::StateEstimate::position_sigma_m;
  const double sigma_before = sigma_over(r, sigma, 7.5, 7.9).max;
  const double sigma_end = sigma_over(r, sigma, 9.4, 9.55).max;
  const double sigma_after = sigma_over(r, sigma, 10.5, 11.0).min;
  for (const auto& s : r.estimates) {
    if (s.t_s > 8.0 && s.t_s < 9.5) {  // dead reckoning: the truth stays inside 4 sigma
      EXPECT_LT(position_error_m(s), 4.0 * s.estimate.position_sigma_m) << s.t_s;
    }
  }
  EXPECT_GT(sigma_end, sigma_before * 1.2);
  EXPECT_LT(sigma_after, sigma_end);
}

TEST(EstimatorConsistency, FloatEpisodeRaisesTheSigmaAndFixedBringsItBack) {
  ClosedLoopConfig c = base(6);
  c.controller.safety.allow_rtk_float = true;
  const ClosedLoopResult r = run_to_the_end_with(c, "rtk_float@8+4");
  const auto sigma = &orchard::firmware::StateEstimate::position_sigma_m;
  const double during = sigma_over(r, sigma, 9.0, 12.0).max;
  const double after = sigma_over(r, sigma, 13.0, 15.0).min;
  for (const auto& s : r.estimates) {
    if (s.t_s > 3.0) {
      EXPECT_LT(position_error_m(s), 4.0 * s.estimate.position_sigma_m + 0.005) << s.t_s;
    }
  }
  EXPECT_GT(during, 0.03);   // float: decimetre corrections, odometry holds it below that
  EXPECT_LT(after, 0.02);    // back to fixed
  // Without allow_rtk_float the float fix is a fault (quality), as before.
  c.controller.safety.allow_rtk_float = false;
  const ClosedLoopResult f = run_closed_loop(c, two_rows());
  EXPECT_EQ(f.final_state, ControllerState::kFault);
}

TEST(EstimatorConsistency, HeadingLossGrowsTheHeadingSigmaThenTheLimitStops) {
  ClosedLoopConfig c = base(7);
  const ClosedLoopResult r = run_to_the_end_with(c, "heading_loss@8+1.2");
  const auto sigma = &orchard::firmware::StateEstimate::heading_sigma_rad;
  const double before = sigma_over(r, sigma, 7.0, 7.9).max;
  const double during = sigma_over(r, sigma, 8.6, 9.2).max;
  for (const auto& s : r.estimates) {
    if (s.t_s > 8.0 && s.t_s < 9.2) {
      const double err = std::abs(orchard::common::angle_diff(s.estimate.T_map_base.yaw_rad,
                                                              s.truth.yaw_rad));
      EXPECT_LT(err, 4.0 * s.estimate.heading_sigma_rad) << s.t_s;
    }
  }
  EXPECT_GT(during, before * 1.2);
  // A tight heading limit turns the same loss into a controlled stop before the backstop.
  c.controller.safety.max_heading_sigma_rad = 1.2 * before;
  const ClosedLoopResult f = run_closed_loop(c, two_rows());
  bool uncertain = false;
  for (const auto& ch : f.states) uncertain |= ch.fault == FaultReason::kHeadingUncertain;
  EXPECT_TRUE(uncertain);
}

TEST(EstimatorConsistency, LatencyIsCompensatedFromTheEpochTime) {
  // A slow receiver: 0.15 s from the epoch to the output.
  auto rms_error = [](double assumed_min_latency_s) {
    ClosedLoopConfig c = base(8);
    c.estimate_rate_hz = 10.0;
    c.sim.rtk.latency_s = 0.15;
    c.controller.estimator.gnss_min_latency_s = assumed_min_latency_s;
    const ClosedLoopResult r = run_closed_loop(c, two_rows());
    double sum = 0.0;
    int n = 0;
    for (const auto& s : r.estimates) {
      if (s.t_s < 3.0 || s.truth_v_mps < 0.5) continue;
      sum += std::pow(position_error_m(s), 2);
      ++n;
    }
    return std::sqrt(sum / n);
  };
  const double compensated = rms_error(0.15), ignored = rms_error(0.0);
  EXPECT_LT(compensated, 0.02);
  EXPECT_GT(ignored, 3.0 * compensated);  // 0.15 s at 1 m/s: about 0.1 m behind
}
