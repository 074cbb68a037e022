#pragma once
// The closed-loop tests' plant (independent of tools/sim): a unicycle at constant speed whose
// yaw rate follows the command through a pure delay and a first-order lag (the chassis), plus
// a constant sideways drift (a cross slope: the disturbance the integral terms exist for),
// integrated by small Euler steps.

#include <cmath>
#include <cstddef>
#include <deque>

#include "common/se2.hpp"

namespace orchard::firmware::testing {

struct LaggedUnicycleConfig {
  double v_mps = 1.0;       ///< constant forward speed [m/s]
  double lag_s = 0.1;       ///< first-order lag of the yaw rate [s]
  double delay_s = 0.04;    ///< pure delay of the command [s]
  double step_s = 0.002;    ///< integration step [s]
  double drift_mps = 0.0;   ///< sideways (+y) drift [m/s]
};

class LaggedUnicycle {
 public:
  LaggedUnicycle(const LaggedUnicycleConfig& c, const common::Se2& start)
      : c_(c),
        pipe_(static_cast<std::size_t>(std::lround(c.delay_s / c.step_s)), 0.0),
        pose_(start) {}

  /// Holds the yaw-rate command `omega_cmd_radps` for `duration_s`.
  void advance(double omega_cmd_radps, double duration_s) {
    const long steps = std::lround(duration_s / c_.step_s);
    const double h = c_.step_s;
    for (long i = 0; i < steps; ++i) {
      pipe_.push_back(omega_cmd_radps);
      const double acting = pipe_.front();
      pipe_.pop_front();
      omega_ += (acting - omega_) * h / c_.lag_s;
      pose_.yaw_rad += omega_ * h;
      pose_.x_m += c_.v_mps * std::cos(pose_.yaw_rad) * h;
      pose_.y_m += (c_.v_mps * std::sin(pose_.yaw_rad) + c_.drift_mps) * h;
    }
  }
  const common::Se2& pose() const { return pose_; }
  double omega_radps() const { return omega_; }
  double v_mps() const { return c_.v_mps; }

 private:
  LaggedUnicycleConfig c_;
  std::deque<double> pipe_;
  common::Se2 pose_;
  double omega_ = 0.0;
};

}  // namespace orchard::firmware::testing
