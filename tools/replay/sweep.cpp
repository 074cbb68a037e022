#include "tools/replay/sweep.hpp"

#include <algorithm>
#include <atomic>
#include <stdexcept>
#include <thread>

#include "tools/replay/bounded_minimize.hpp"

namespace orchard::replay {
namespace {

std::pair<double, double> range_of(const std::vector<double>& v) {
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  return {*lo, *hi};
}

// The refined pure-pursuit gains on top of `like` (the best grid point: its law, LQR weights
// and estimator noise stay).
GainSet from_vector(const std::vector<double>& x, GainSet like) {
  like.lookahead_base_m = x[0];
  like.lookahead_gain_s = x[1];
  like.integral_gain = x[2];
  like.lateral_accel_max_mps2 = x[3];
  like.lookahead_curvature_ratio = x[4];
  return like;
}
std::vector<double> to_vector(const GainSet& g) {
  return {g.lookahead_base_m, g.lookahead_gain_s, g.integral_gain, g.lateral_accel_max_mps2,
          g.lookahead_curvature_ratio};
}

}  // namespace

namespace {

// Crosses every point of `in` with the values of `list` put in by `set` (an empty list keeps
// the points as they are: not swept).
template <typename T, typename Set>
std::vector<GainSet> cross(const std::vector<GainSet>& in, const std::vector<T>& list, Set set) {
  if (list.empty()) return in;
  std::vector<GainSet> out;
  out.reserve(in.size() * list.size());
  for (const GainSet& g : in) {
    for (const T& v : list) {
      GainSet h = g;
      set(h, v);
      out.push_back(h);
    }
  }
  return out;
}

}  // namespace

std::vector<GainSet> grid_points(const SweepGrid& g) {
  std::vector<GainSet> out;
  out.reserve(g.size());
  for (double ld0 : g.lookahead_base_m) {
    for (double kv : g.lookahead_gain_s) {
      for (double ki : g.integral_gain) {
        for (double alat : g.lateral_accel_max_mps2) {
          for (double ratio : g.lookahead_curvature_ratio) {
            out.push_back(pure_pursuit_gains(ld0, kv, ki, alat, ratio));
          }
        }
      }
    }
  }
  out = cross(out, g.law, [](GainSet& p, firmware::TrackingLaw v) { p.law = v; });
  out = cross(out, g.lqr_weight_lateral, [](GainSet& p, double v) { p.lqr_weight_lateral = v; });
  out = cross(out, g.lqr_weight_heading, [](GainSet& p, double v) { p.lqr_weight_heading = v; });
  out = cross(out, g.lqr_weight_omega, [](GainSet& p, double v) { p.lqr_weight_omega = v; });
  out = cross(out, g.lqr_weight_integral, [](GainSet& p, double v) { p.lqr_weight_integral = v; });
  out = cross(out, g.estimator_yaw_noise_rad2pm,
              [](GainSet& p, double v) { p.estimator_yaw_noise_rad2pm = v; });
  out = cross(out, g.estimator_lateral_noise_m2pm,
              [](GainSet& p, double v) { p.estimator_lateral_noise_m2pm = v; });
  return out;
}

std::vector<ResimResult> evaluate_parallel(const common::Path& path, const common::Se2& start,
                                           const std::vector<GainSet>& candidates,
                                           const ResimConfig& config, unsigned threads,
                                           const SweepProgress& progress) {
  if (threads == 0) throw std::invalid_argument("evaluate_parallel: threads must be >= 1");
  std::vector<ResimResult> results(candidates.size());
  std::atomic<std::size_t> next{0}, done{0};
  auto worker = [&] {
    for (std::size_t i = next++; i < candidates.size(); i = next++) {
      results[i] = evaluate_gains(path, start, candidates[i], config, false);
      const std::size_t d = ++done;
      if (progress) progress(d, candidates.size());
    }
  };
  std::vector<std::thread> pool;
  const unsigned n = std::min<unsigned>(threads, static_cast<unsigned>(candidates.size()));
  for (unsigned t = 1; t < n; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  return results;
}

SweepResult sweep_gains(const common::Path& path, const common::Se2& start,
                        const GainSet& baseline, const SweepGrid& grid, const ResimConfig& config,
                        const SweepConfig& sweep, const SweepProgress& progress) {
  std::vector<GainSet> cands = grid_points(grid);
  if (cands.empty()) throw std::invalid_argument("sweep_gains: the grid is empty");
  cands.push_back(baseline);
  const std::size_t total = cands.size() + (sweep.refine ? sweep.refine_evaluations : 0);
  std::atomic<std::size_t> reported{0};
  auto relay = [&](std::size_t, std::size_t) {
    if (progress) progress(++reported, total);
  };
  const std::vector<ResimResult> results =
      evaluate_parallel(path, start, cands, config, sweep.threads, relay);
  SweepResult out;
  out.baseline = {baseline, results.back(), false};
  for (std::size_t i = 0; i + 1 < cands.size(); ++i) out.ranked.push_back({cands[i], results[i]});
  auto by_objective = [](const Candidate& a, const Candidate& b) {
    return a.result.objective < b.result.objective;
  };
  std::sort(out.ranked.begin(), out.ranked.end(), by_objective);
  if (sweep.refine && sweep.refine_evaluations > 0) {
    const auto [l0, l1] = range_of(grid.lookahead_base_m);
    const auto [k0, k1] = range_of(grid.lookahead_gain_s);
    const auto [i0, i1] = range_of(grid.integral_gain);
    const auto [a0, a1] = range_of(grid.lateral_accel_max_mps2);
    const auto [r0, r1] = range_of(grid.lookahead_curvature_ratio);
    const std::vector<double> lo{l0, k0, i0, a0, r0}, hi{l1, k1, i1, a1, r1};
    std::vector<Candidate> visited;
    const GainSet best_grid = out.ranked.front().gains;
    auto cost = [&](const std::vector<double>& x) {
      const GainSet g = from_vector(x, best_grid);
      Candidate c{g, evaluate_gains(path, start, g, config), true};
      relay(0, 0);
      visited.push_back(c);
      return c.result.objective;
    };
    BoundedMinimizeConfig bc;
    bc.method = sweep.refine_method;
    bc.max_evaluations = sweep.refine_evaluations;
    const BoundedMinimizeResult br =
        bounded_minimize(cost, to_vector(out.ranked.front().gains), lo, hi, bc);
    out.refine_best_so_far = br.best_so_far;
    out.refine_stop_reason = br.stop_reason;
    for (const Candidate& v : visited) {
      const bool seen = std::any_of(out.ranked.begin(), out.ranked.end(), [&v](const Candidate& c) {
        return to_vector(c.gains) == to_vector(v.gains);
      });
      if (!seen) out.ranked.push_back(v);  // an optimiser may revisit a point
    }
    std::stable_sort(out.ranked.begin(), out.ranked.end(), by_objective);
  }
  return out;
}

}  // namespace orchard::replay
