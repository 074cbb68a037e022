#pragma once
/// Small helpers on time series: uniform resampling and interpolation of recorded samples.

#include <algorithm>
#include <cstddef>
#include <vector>

namespace orchard::replay {

/// A scalar time series with increasing times.
struct Series {
  std::vector<double> t_s;
  std::vector<double> value;
  std::size_t size() const { return t_s.size(); }
  bool empty() const { return t_s.empty(); }
};

/// Linear interpolation at t (clamped at the ends). Requires a non-empty series.
double interpolate(const Series& s, double t_s);
/// Zero-order hold: the last value at or before t (the first value before the start).
double hold(const Series& s, double t_s);

/// Sorts by time and drops samples whose time does not increase.
Series make_series(std::vector<double> t_s, std::vector<double> value);

/// Times t0, t0+dt, ... <= t1.
std::vector<double> uniform_times(double t0_s, double t1_s, double dt_s);

/// Central-difference derivative of a series sampled at arbitrary times, over a window of
/// +-half_window_s (smooths measurement noise); result at the series' own times.
Series derivative(const Series& s, double half_window_s);

}  // namespace orchard::replay
