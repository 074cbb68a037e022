#pragma once
/// The mission report: Markdown with the figures of every stage, and a map picture with the
/// planned and the driven paths.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "tools/mission/mission_link.hpp"

namespace orchard::mission {

struct StartPose {
  double x_m = 0.0, y_m = 0.0, yaw_rad = 0.0;
};

/// One stage of the mission and what it cost.
struct StageTime {
  std::string name;
  double wall_s = 0.0;
  double cpu_s = -1.0;  ///< user + system of the stage's own process; < 0: not measured
};

struct MissionFacts {
  std::string lcm_url;
  StartPose start;
  PlanOutcome plan;
  DriveOutcome drive;
  firmware::LoopStatsSummary timing;         ///< last CONTROLLER_STATUS
  std::vector<Eigen::Vector2d> planned_m;    ///< PATH samples
  std::vector<Eigen::Vector2d> driven_m;     ///< SIM_TRUTH positions
  std::string eval_text;                     ///< orchard-eval's Table 2 output
  std::string world_dir, map_dir, mission_log;
  /// The path the mission delivered, written for orchard-eval (empty: none held), so Table 2
  /// does not hang on lcm-logger having caught the path in a burst of traffic.
  std::string path_csv;
  double wall_s = 0.0;
  std::vector<StageTime> stages;             ///< in the order they ran
  bool fast = false;                         ///< lockstep simulated time
  bool datum_known = false;                  ///< the map frame's datum (world config)
  double datum_latitude_deg = 0.0, datum_longitude_deg = 0.0, datum_height_m = 0.0;
};

/// Writes OUT/report.md and OUT/map.png (+ map.svg); returns the Markdown. Throws naming the
/// file on I/O errors; a missing stage output is reported in the text, not fatal.
std::string write_report(const std::string& out_dir, const MissionFacts& facts);

}  // namespace orchard::mission
