#pragma once
/// Writers of the replay's results: Table 2 and loop timing (Markdown), identification
/// (Markdown and a YAML plant snippet), the sweep (Markdown and CSV), the best gains as a
/// controller.yaml snippet, and PNG plots. Every file is written to a temporary name and
/// renamed into place, so a file that exists is complete.

#include <string>
#include <vector>

#include "tools/replay/identify.hpp"
#include "tools/replay/score.hpp"
#include "tools/replay/sweep.hpp"

namespace orchard::replay {

/// Table 2 layout beside the paper's numbers, plus the loop timing.
std::string score_markdown(const RunScore& score, const std::string& title);
/// The fits with their quality.
std::string identification_markdown(const PlantIdentification& id);
/// A YAML `plant:` section for the simulator with the identified values.
std::string plant_yaml(const PlantIdentification& id, const sim::VehiclePlantConfig& plant);

/// One row per candidate, best first (the objective's definition in the header).
std::string sweep_csv(const SweepResult& sweep);
std::string sweep_markdown(const SweepResult& sweep, const ObjectiveWeights& weights,
                           std::size_t top_rows = 20);
/// The best gains as controller.yaml keys (pure_pursuit.*, speed.*), with the objective.
std::string gains_yaml(const Candidate& best, const Candidate& baseline);

/// Lateral deviation against arc length, baseline and tuned (re-simulated), and the recorded
/// run when given.
void plot_lateral(const std::string& png, const eval::TrackingStats& baseline,
                  const eval::TrackingStats& tuned, const eval::TrackingStats* recorded);
/// The path and the driven trajectories on the map.
void plot_paths(const std::string& png, const common::Path& path,
                const std::vector<eval::TrajectorySample>& baseline,
                const std::vector<eval::TrajectorySample>& tuned,
                const std::vector<eval::TrajectorySample>* recorded);
/// Heat map of the objective over Ld0 x Kv (the best over the other gains at each cell).
void plot_heatmap(const std::string& png, const SweepResult& sweep, const SweepGrid& grid);

}  // namespace orchard::replay
