#pragma once
/// The wider experiment of issue 17: Table 2 over a matrix of path speeds, surfaces and RTK
/// rates, for the paper's controller and the new default, each over the same seeds. Runs the
/// controller core in-process against the simulated robot on simulated time.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "common/path.hpp"
#include "tools/eval/tracking_stats.hpp"
#include "tools/sim/closed_loop.hpp"
#include "tools/sim/test_paths.hpp"

namespace orchard::sim {

/// Across seeds: mean of the per-run means, max of the per-run maxima, runs meeting targets.
struct SeedSummary {
  int n = 0, met = 0;
  double row_mean_m = 0, row_max_m = 0, turn_mean_m = 0, turn_max_m = 0;
  double overall_mean_m = 0, overall_max_m = 0;
  int not_finished = 0;  ///< runs that did not reach FINISHED
  void add(const eval::TrackingStats& s, bool finished);
  double row_mean() const { return n ? row_mean_m / n : 0.0; }
  double turn_mean() const { return n ? turn_mean_m / n : 0.0; }
  double overall_mean() const { return n ? overall_mean_m / n : 0.0; }
  /// "straight 0.0124 / 0.0547, U-turn 0.0309 / 0.0701, overall ... m (mean / worst max)"
  std::string text(bool targets) const;
};

/// One cell of the matrix.
struct MatrixCell {
  double speed_mps = 1.0;
  std::string surface = "grass";
  double rtk_rate_hz = 20.0;
};

struct MatrixConfig {
  std::vector<double> speeds_mps{0.5, 1.0, 1.5};
  std::vector<std::string> surfaces{"concrete", "grass", "loose_soil"};
  std::vector<double> rtk_rates_hz{5.0, 10.0, 20.0};
  double control_rate_hz = 50.0;
  int64_t first_seed = 101;
  int seeds = 10;
  std::string style = "smooth";       ///< smooth | comb (the built-in two rows)
  TwoRowConfig rows{};                ///< speed_mps is set per cell
  ClosedLoopConfig base{};            ///< the simulated robot and the new controller
  firmware::ControllerConfig paper{}; ///< the paper's controller
};

struct CellResult {
  MatrixCell cell;
  SeedSummary paper, ours;
  /// Ours worse than the paper on straight mean, straight max, U-turn mean or U-turn max.
  bool worse_than_paper() const;
};

/// One closed-loop run of a controller on a cell with one seed.
eval::TrackingStats run_cell_seed(const MatrixConfig& config, const MatrixCell& cell,
                                  const firmware::ControllerConfig& controller, int64_t seed,
                                  bool* finished = nullptr);

/// Runs every cell (paper and ours, every seed). `progress` (optional) is called per cell.
std::vector<CellResult> run_matrix(const MatrixConfig& config,
                                   const std::function<void(const CellResult&)>& progress = {});

/// Table 2 of one cell, paper beside ours.
std::string format_cell(const CellResult& result, const MatrixConfig& config);
/// Cells where ours loses, the grass 1 m/s targets, and a one-line verdict.
std::string format_summary(const std::vector<CellResult>& results, const MatrixConfig& config);

}  // namespace orchard::sim
