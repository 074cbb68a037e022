#include "tools/replay/signal.hpp"

#include <numeric>
#include <stdexcept>

namespace orchard::replay {

double interpolate(const Series& s, double t) {
  if (s.empty()) throw std::invalid_argument("interpolate: empty series");
  if (t <= s.t_s.front()) return s.value.front();
  if (t >= s.t_s.back()) return s.value.back();
  const auto it = std::upper_bound(s.t_s.begin(), s.t_s.end(), t);
  const std::size_t i = static_cast<std::size_t>(it - s.t_s.begin());
  const double t0 = s.t_s[i - 1], t1 = s.t_s[i];
  const double w = (t - t0) / (t1 - t0);
  return s.value[i - 1] + w * (s.value[i] - s.value[i - 1]);
}

double hold(const Series& s, double t) {
  if (s.empty()) throw std::invalid_argument("hold: empty series");
  const auto it = std::upper_bound(s.t_s.begin(), s.t_s.end(), t);
  if (it == s.t_s.begin()) return s.value.front();
  return s.value[static_cast<std::size_t>(it - s.t_s.begin()) - 1];
}

Series make_series(std::vector<double> t, std::vector<double> v) {
  std::vector<std::size_t> order(t.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&t](auto a, auto b) { return t[a] < t[b]; });
  Series s;
  for (std::size_t i : order) {
    if (!s.empty() && t[i] <= s.t_s.back()) continue;
    s.t_s.push_back(t[i]);
    s.value.push_back(v[i]);
  }
  return s;
}

std::vector<double> uniform_times(double t0, double t1, double dt) {
  if (!(dt > 0.0)) throw std::invalid_argument("uniform_times: dt must be positive");
  std::vector<double> out;
  if (t1 < t0) return out;
  const auto n = static_cast<std::size_t>((t1 - t0) / dt) + 1;
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i) out.push_back(t0 + dt * static_cast<double>(i));
  return out;
}

Series derivative(const Series& s, double half_window) {
  Series d;
  d.t_s = s.t_s;
  d.value.assign(s.size(), 0.0);
  if (s.size() < 2) return d;
  std::size_t lo = 0, hi = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    while (s.t_s[i] - s.t_s[lo] > half_window && lo < i) ++lo;
    while (hi + 1 < s.size() && s.t_s[hi + 1] - s.t_s[i] <= half_window) ++hi;
    std::size_t a = lo, b = std::max(hi, i);
    if (a == b) {
      if (b + 1 < s.size()) {
        ++b;
      } else {
        --a;
      }
    }
    d.value[i] = (s.value[b] - s.value[a]) / (s.t_s[b] - s.t_s[a]);
  }
  return d;
}

}  // namespace orchard::replay
