#include "tools/replay/resim.hpp"

#include <algorithm>
#include <cmath>
#include <deque>

namespace orchard::replay {
namespace {

constexpr int64_t kStartNs = 1'000'000'000;  // 0 means "never" to the controller

int64_t to_ns(double t_s) { return kStartNs + static_cast<int64_t>(std::llround(t_s * 1e9)); }

/// A receiver epoch on its way to the controller (available after the latency).
constexpr int64_t kUtcStartUs = 1'765'540'800'000'000;  // any fixed epoch: only differences count

struct PendingFix {
  double available_s;
  sim::RtkEpoch epoch;
};

/// The simulated robot between two control cycles: plant, receiver, chassis reports.
class SimulatedRobot {
 public:
  SimulatedRobot(const ResimConfig& c, const common::Se2& start, uint64_t seed)
      : plant_(seeded_plant(c.plant, seed), start), receiver_(seeded_rx(c.receiver, seed), c.datum),
        epoch_period_s_(1.0 / c.receiver.rate_hz), chassis_period_s_(1.0 / c.chassis_feedback_hz) {}

  /// Advances to t + dt, sampling the receiver at its epochs on the way.
  void advance(double dt_s) {
    const double t_end = plant_.state().t_s + dt_s;
    while (next_epoch_s_ <= t_end) {
      const double h = next_epoch_s_ - plant_.state().t_s;
      if (h > 1e-9) plant_.step(h);
      const sim::PlantState& s = plant_.state();
      const sim::RtkTruth truth{s.pose, s.v_mps, s.v_lateral_mps, s.omega_radps};
      pending_.push_back({next_epoch_s_ + receiver_.config().latency_s,
                          receiver_.sample(next_epoch_s_, truth, sim::FixMode::kFixed)});
      next_epoch_s_ += epoch_period_s_;
    }
    const double h = t_end - plant_.state().t_s;
    if (h > 1e-9) plant_.step(h);
    while (next_chassis_s_ <= t_end) {
      chassis_time_s_ = next_chassis_s_;
      chassis_v_mps_ = plant_.measured_v_mps();
      chassis_omega_radps_ = plant_.measured_omega_radps();
      next_chassis_s_ += chassis_period_s_;
    }
  }

  /// Fills the controller's GNSS and chassis inputs as of time t.
  void inputs(double t_s, firmware::ControllerInputs& in) {
    delivered_.clear();
    while (!pending_.empty() && pending_.front().available_s <= t_s) {
      const sim::RtkEpoch& e = pending_.front().epoch;
      in.gnss_position_time_ns = in.gnss_heading_time_ns = to_ns(pending_.front().available_s);
      in.gnss_quality = e.quality;
      in.antenna_east_m = e.enu_m.x();
      in.antenna_north_m = e.enu_m.y();
      in.heading_true_deg = e.heading_deg;
      // For the estimator: the epoch (UTC from the simulated time) and the GST sigmas.
      in.gnss_epoch_utime_us = kUtcStartUs + static_cast<int64_t>(std::llround(e.t_s * 1e6));
      in.gnss_gst_valid = true;
      in.gnss_std_east_m = e.std_east_m;
      in.gnss_std_north_m = e.std_north_m;
      delivered_.push_back(e);
      pending_.pop_front();
    }
    if (chassis_time_s_ >= 0.0) in.chassis_time_ns = to_ns(chassis_time_s_);
    in.chassis_v_mps = chassis_v_mps_;
    in.chassis_omega_radps = chassis_omega_radps_;
    in.chassis_motion_time_ns = in.chassis_time_ns;
  }

  sim::VehiclePlant& plant() { return plant_; }
  const std::vector<sim::RtkEpoch>& delivered() const { return delivered_; }

 private:
  static sim::VehiclePlantConfig seeded_plant(sim::VehiclePlantConfig c, uint64_t seed) {
    c.seed = seed * 2 + 1;
    return c;
  }
  static sim::RtkReceiverConfig seeded_rx(sim::RtkReceiverConfig c, uint64_t seed) {
    c.seed = seed * 2 + 2;
    return c;
  }

  sim::VehiclePlant plant_;
  sim::RtkReceiver receiver_;
  std::deque<PendingFix> pending_;
  std::vector<sim::RtkEpoch> delivered_;
  double epoch_period_s_, chassis_period_s_;
  double next_epoch_s_ = 0.0, next_chassis_s_ = 0.0;
  double chassis_time_s_ = -1.0, chassis_v_mps_ = 0.0, chassis_omega_radps_ = 0.0;
};

double mean_speed(const common::Path& path) {
  double sum = 0.0;
  for (const auto& s : path.samples()) sum += s.speed_mps;
  return std::max(0.1, sum / static_cast<double>(path.size()));
}

}  // namespace

firmware::ControllerConfig with_gains(firmware::ControllerConfig c, const GainSet& g) {
  c.pure_pursuit.lookahead_base_m = g.lookahead_base_m;
  c.pure_pursuit.lookahead_gain_s = g.lookahead_gain_s;
  c.pure_pursuit.integral_gain = g.integral_gain;
  c.speed.lateral_accel_max_mps2 = g.lateral_accel_max_mps2;
  c.pure_pursuit.lookahead_curvature_ratio = g.lookahead_curvature_ratio;
  if (g.law) c.law = *g.law;
  if (g.lqr_weight_lateral) c.lqr.weight_lateral = *g.lqr_weight_lateral;
  if (g.lqr_weight_heading) c.lqr.weight_heading = *g.lqr_weight_heading;
  if (g.lqr_weight_omega) c.lqr.weight_omega = *g.lqr_weight_omega;
  if (g.lqr_weight_integral) c.lqr.weight_integral = *g.lqr_weight_integral;
  if (g.estimator_yaw_noise_rad2pm) c.estimator.yaw_noise_rad2pm = *g.estimator_yaw_noise_rad2pm;
  if (g.estimator_lateral_noise_m2pm) {
    c.estimator.lateral_noise_m2pm = *g.estimator_lateral_noise_m2pm;
  }
  return c;
}

firmware::StateEstimatorConfig estimator_for(const PlantIdentification& id,
                                             firmware::StateEstimatorConfig e) {
  if (id.gnss.sigma_position_m > 0.0) e.rtk_sigma_fixed_m = id.gnss.sigma_position_m;
  if (id.gnss.sigma_heading_rad > 0.0) e.heading_sigma_rad = id.gnss.sigma_heading_rad;
  if (id.gnss.latency_s > 0.0) e.gnss_min_latency_s = id.gnss.latency_s;
  if (id.slip.ok) e.icr_expansion_prior = id.slip.icr_expansion_base;
  return e;
}

sim::RtkReceiverConfig receiver_for(const GnssNoise& n, sim::RtkReceiverConfig base) {
  // Keep the receiver model's split between slow (correlated) and white error, scaled so the
  // per-axis total matches the recorded sigma.
  sim::RtkNoiseConfig& f = base.fixed;
  const double total = std::hypot(f.sigma_h_correlated_m, f.sigma_h_white_m);
  if (total > 0.0 && n.sigma_position_m > 0.0) {
    const double k = n.sigma_position_m / total;
    f.sigma_h_correlated_m *= k;
    f.sigma_h_white_m *= k;
  }
  f.heading_sigma_deg = n.sigma_heading_rad * 180.0 / M_PI;
  base.rate_hz = std::clamp(n.rate_hz, 1.0, 20.0);
  if (n.from_truth) base.latency_s = std::clamp(n.latency_s, 0.0, 0.5);
  return base;
}

double objective(const eval::TrackingStats& s, bool finished, double time_s,
                 const ObjectiveWeights& w) {
  double j = w.row_mean * s.row.mean_abs_lateral_m + w.row_max * s.row.max_abs_lateral_m +
             w.turn_mean * s.turn.mean_abs_lateral_m + w.turn_max * s.turn.max_abs_lateral_m +
             w.time_per_s * time_s;
  if (!finished) {
    const double progress = s.path_length_m > 0.0 ? s.progress_m / s.path_length_m : 0.0;
    j += w.unfinished_m * std::max(0.05, 1.0 - progress);
  }
  return j;
}

ResimResult resimulate(const common::Path& path, const common::Se2& start, const GainSet& gains,
                       const ResimConfig& c, uint64_t seed, bool keep_trajectory,
                       const ResimObserver& observer) {
  firmware::ControllerConfig controller_config = with_gains(c.controller, gains);
  controller_config.lqr.period_s = 1.0 / c.rate_hz;  // the LQR is designed per rate
  firmware::Controller controller(controller_config);
  SimulatedRobot robot(c, start, seed);
  const double dt = 1.0 / c.rate_hz;
  const double t_max = c.timeout_factor * path.length_m() / mean_speed(path) + 20.0;
  firmware::ControllerInputs in;
  in.dt_s = dt;
  in.path = {&path, 1, true};
  std::vector<eval::TrajectorySample> traj;
  traj.reserve(static_cast<std::size_t>(t_max / dt) + 2);
  ResimResult r;
  bool started = false;
  for (int64_t k = 0; static_cast<double>(k) * dt < t_max; ++k) {
    const double t = static_cast<double>(k) * dt;
    in.now_ns = to_ns(t);
    robot.inputs(t, in);
    // Start once the first fix and chassis report are in, as an operator would.
    in.request = firmware::Request::kNone;
    if (!started && in.gnss_position_time_ns != 0 && in.chassis_time_ns != 0) {
      in.request = firmware::Request::kStart;
      started = true;
    }
    const firmware::ControllerOutput out = controller.step(in);
    robot.plant().command(out.v_mps, out.omega_radps);
    robot.advance(dt);
    const sim::PlantState& s = robot.plant().state();
    traj.push_back({s.t_s, s.pose.x_m, s.pose.y_m, s.pose.yaw_rad, s.v_mps});
    if (observer) {
      observer({t, &out, &s, robot.plant().measured_v_mps(), robot.plant().measured_omega_radps(),
                &robot.delivered()});
    }
    const bool done = out.state == firmware::ControllerState::kFinished ||
                      out.state == firmware::ControllerState::kFault;
    if (started && done && std::abs(s.v_mps) < 0.01) break;
  }
  r.finished = controller.state() == firmware::ControllerState::kFinished;
  r.end_state = firmware::to_string(controller.state());
  if (controller.fault() != firmware::FaultReason::kNone) {
    r.end_state += std::string(" (") + firmware::to_string(controller.fault()) + ")";
  }
  r.time_s = traj.empty() ? 0.0 : traj.back().t_s;
  r.stats = eval::evaluate_tracking(path, traj, c.stats);
  r.objective = objective(r.stats, r.finished, r.time_s, c.weights);
  if (keep_trajectory) r.trajectory = std::move(traj);
  return r;
}

ResimResult evaluate_gains(const common::Path& path, const common::Se2& start,
                           const GainSet& gains, const ResimConfig& c, bool keep_trajectory) {
  ResimResult first = resimulate(path, start, gains, c, c.seed, keep_trajectory);
  double sum = first.objective;
  const int n = std::max(1, c.noise_seeds);
  for (int i = 1; i < n; ++i) {
    sum += resimulate(path, start, gains, c, c.seed + static_cast<uint64_t>(i), false).objective;
  }
  first.objective = sum / n;
  return first;
}

}  // namespace orchard::replay
