#include "tools/replay/nelder_mead.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace orchard::replay {
namespace {

using Vec = std::vector<double>;

Vec clamp_box(Vec x, const Vec& lo, const Vec& hi) {
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = std::clamp(x[i], lo[i], hi[i]);
  return x;
}

Vec affine(const Vec& a, const Vec& b, double t) {  // a + t * (b - a)
  Vec r(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) r[i] = a[i] + t * (b[i] - a[i]);
  return r;
}

}  // namespace

NelderMeadResult nelder_mead(const std::function<double(const Vec&)>& f, Vec x0,
                             const Vec& step, const Vec& lower, const Vec& upper,
                             const NelderMeadConfig& config) {
  const std::size_t n = x0.size();
  if (n == 0 || step.size() != n || lower.size() != n || upper.size() != n) {
    throw std::invalid_argument("nelder_mead: x0, step and bounds must have one size > 0");
  }
  NelderMeadResult res;
  auto eval = [&](const Vec& x) {
    ++res.evaluations;
    const double c = f(x);
    return std::isfinite(c) ? c : 1e300;
  };
  std::vector<Vec> pts{clamp_box(std::move(x0), lower, upper)};
  for (std::size_t i = 0; i < n; ++i) {
    Vec p = pts[0];
    p[i] += step[i];
    if (p[i] > upper[i]) p[i] = pts[0][i] - step[i];
    pts.push_back(clamp_box(std::move(p), lower, upper));
  }
  std::vector<double> cost;
  for (const Vec& p : pts) cost.push_back(eval(p));
  std::vector<std::size_t> idx(n + 1);
  while (res.evaluations < config.max_evaluations) {
    std::iota(idx.begin(), idx.end(), std::size_t{0});
    std::sort(idx.begin(), idx.end(), [&](auto a, auto b) { return cost[a] < cost[b]; });
    const std::size_t best = idx.front(), worst = idx.back(), second = idx[n - 1];
    if (cost[worst] - cost[best] < config.tolerance) {
      res.converged = true;
      break;
    }
    Vec centroid(n, 0.0);
    for (std::size_t k = 0; k < n; ++k) {
      for (std::size_t i = 0; i < n; ++i) centroid[i] += pts[idx[k]][i] / static_cast<double>(n);
    }
    const Vec xr = clamp_box(affine(centroid, pts[worst], -1.0), lower, upper);
    const double cr = eval(xr);
    if (cr < cost[best]) {
      const Vec xe = clamp_box(affine(centroid, pts[worst], -2.0), lower, upper);
      const double ce = eval(xe);
      pts[worst] = ce < cr ? xe : xr;
      cost[worst] = std::min(ce, cr);
    } else if (cr < cost[second]) {
      pts[worst] = xr;
      cost[worst] = cr;
    } else {
      const bool outside = cr < cost[worst];
      const Vec xc = affine(centroid, outside ? xr : pts[worst], 0.5);
      const double cc = eval(xc);
      if (cc < std::min(cr, cost[worst])) {
        pts[worst] = xc;
        cost[worst] = cc;
      } else {  // shrink towards the best point
        for (std::size_t k = 1; k <= n; ++k) {
          pts[idx[k]] = affine(pts[best], pts[idx[k]], 0.5);
          cost[idx[k]] = eval(pts[idx[k]]);
        }
      }
    }
  }
  const auto best_it = std::min_element(cost.begin(), cost.end());
  res.x = pts[static_cast<std::size_t>(best_it - cost.begin())];
  res.cost = *best_it;
  return res;
}

}  // namespace orchard::replay
