#pragma once
/// Gain tuning by re-simulation: a grid over Ld0 x Kv x Ki x lateral-acceleration limit run in
/// parallel (std::thread, thread count passed in), optionally refined inside the grid's box by
/// a bounded optimiser (NLopt SBPLX by default; bounded_minimize.hpp) from the best grid
/// point, every candidate ranked by the stated objective (resim.hpp).

#include <functional>
#include <string>
#include <vector>

#include "tools/replay/bounded_minimize.hpp"
#include "tools/replay/resim.hpp"

namespace orchard::replay {

struct SweepGrid {
  std::vector<double> lookahead_base_m{0.6, 0.8, 1.0, 1.3, 1.6};
  std::vector<double> lookahead_gain_s{0.3, 0.6, 1.0, 1.5};
  std::vector<double> integral_gain{0.0, 0.25, 0.5, 1.0};
  std::vector<double> lateral_accel_max_mps2{0.5};
  std::vector<double> lookahead_curvature_ratio{0.5};
  // The new modes (empty: not swept, the controller config's value).
  std::vector<firmware::TrackingLaw> law;
  std::vector<double> lqr_weight_lateral, lqr_weight_heading, lqr_weight_omega;
  std::vector<double> lqr_weight_integral;
  std::vector<double> estimator_yaw_noise_rad2pm, estimator_lateral_noise_m2pm;
  std::size_t size() const {
    const auto n = [](std::size_t k) { return k == 0 ? std::size_t{1} : k; };
    return lookahead_base_m.size() * lookahead_gain_s.size() * integral_gain.size() *
           lateral_accel_max_mps2.size() * lookahead_curvature_ratio.size() * n(law.size()) *
           n(lqr_weight_lateral.size()) * n(lqr_weight_heading.size()) *
           n(lqr_weight_omega.size()) * n(lqr_weight_integral.size()) *
           n(estimator_yaw_noise_rad2pm.size()) * n(estimator_lateral_noise_m2pm.size());
  }
};

/// Every combination of the grid, Ld0 slowest-varying.
std::vector<GainSet> grid_points(const SweepGrid& grid);

struct SweepConfig {
  unsigned threads = 2;          ///< worker threads (>= 1)
  bool refine = true;            ///< bounded local search from the best grid point
  int refine_evaluations = 20;   ///< its budget
  BoundedMethod refine_method = BoundedMethod::kSbplx;  ///< NLopt SBPLX/BOBYQA or Nelder-Mead
};

struct Candidate {
  GainSet gains;
  ResimResult result;            ///< without trajectory
  bool from_refinement = false;
};

struct SweepResult {
  Candidate baseline;               ///< the recorded run's gains, re-simulated
  std::vector<Candidate> ranked;    ///< all candidates, best objective first
  std::vector<double> refine_best_so_far;  ///< best objective after each refinement evaluation
  std::string refine_stop_reason;          ///< why the refinement stopped
  const Candidate& best() const { return ranked.front(); }
};

/// Called after each evaluated candidate with (done, total); may be called from any worker
/// thread (the callee must be thread-safe).
using SweepProgress = std::function<void(std::size_t done, std::size_t total)>;

/// Evaluates `candidates` on `threads` workers; results in the same order.
std::vector<ResimResult> evaluate_parallel(const common::Path& path, const common::Se2& start,
                                           const std::vector<GainSet>& candidates,
                                           const ResimConfig& config, unsigned threads,
                                           const SweepProgress& progress = {});

/// The full sweep: baseline, grid, refinement, ranking.
SweepResult sweep_gains(const common::Path& path, const common::Se2& start,
                        const GainSet& baseline, const SweepGrid& grid,
                        const ResimConfig& config, const SweepConfig& sweep,
                        const SweepProgress& progress = {});

}  // namespace orchard::replay
