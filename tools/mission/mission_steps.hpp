#pragma once
/// The steps of the simulated orchard mission, each running one of the project's executables.

#include <functional>
#include <string>
#include <vector>

namespace orchard::mission {

struct MissionOptions {
  std::string build_dir;          ///< build tree with the executables
  std::string source_dir;         ///< source tree (config/)
  std::string out_dir = "report"; ///< report folder, written as OUT.partial; work files in OUT/work
  bool small_world = true;        ///< the vineyard tool's --small world (8 rows, 30 m)
  bool whole_field = false;       ///< cover every lane
  int lanes = 3;                  ///< lanes to cover otherwise
  double rate_hz = 50.0;          ///< controller rate [Hz]
  double speed_mps = 1.0;         ///< cruise speed [m/s]
  int max_scans = 0;              ///< limit the mapping drive (0 = whole drive)
  double drive_timeout_s = 0.0;   ///< give up after this much simulated time (0: from the path length) [s]
  double batch_timeout_s = 3600.0;///< longest world generation, mapping or evaluation [s]
  int seed = 1;                   ///< simulator seed
  std::vector<std::string> controller_set;  ///< extra `--set key=value` for the controller
  bool reuse = false;             ///< keep an existing world and map in OUT/work
  bool fast = false;              ///< lockstep simulated time (sim clock), as fast as the CPU allows
  int lcm_port = 0;               ///< multicast port of the mission's bus (0: 7700 + pid % 200)
};

/// Runs the mission; returns the process exit code (0 = mission completed and report written).
/// `stop_requested` is polled throughout (Ctrl-C): every child process is stopped cleanly.
int run_mission(const MissionOptions& options, const std::function<bool()>& stop_requested);

}  // namespace orchard::mission
