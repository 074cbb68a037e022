#pragma once
/// The CLI commands of orchard-planner (plan, goal, rows), each returning an exit code and
/// logging what it does.

#include <optional>
#include <string>

#include "planner/app/planner_config.hpp"

namespace orchard::planner::app {

struct PlanArgs {
  std::string map_path;
  std::string field_path;           ///< empty: detect rows from the grid
  std::string start;                ///< "x,y,yaw"
  std::string goal;                 ///< "x,y,yaw" (goal command)
  std::string out_dir;
  bool comb = false;                ///< the plain comb path (no smoothing)
  int first_lane = -1, last_lane = -1;
};

/// Full coverage: writes path.csv, path.geojson, plan.png into out_dir; prints a summary.
int run_plan(const AppConfig& config, const PlanArgs& args);
/// Point-to-point plan from start to goal; same outputs.
int run_goal(const AppConfig& config, const PlanArgs& args);
struct SynthArgs {
  std::string out_dir;
  int rows = 3;                 ///< vine rows (lanes = rows + 1, inner lanes 1 .. rows - 1)
  double spacing_m = 3.0;
  double row_length_m = 30.0;
  double headland_m = 8.0;
  double resolution_m = 0.05;
  double row_width_m = 0.4;
};
/// Writes a synthetic vineyard: grid.yaml + grid.pgm (map_server) and field.yaml (ENU rows),
/// and prints the start pose at the first inner lane's entry.
int run_synth(const AppConfig& config, const SynthArgs& args);

/// Detects rows in the grid and writes them as a field YAML to `out_path`.
int run_rows(const AppConfig& config, const std::string& map_path, const std::string& out_path);

}  // namespace orchard::planner::app
