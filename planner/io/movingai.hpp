#pragma once
/// Moving AI Lab grid benchmark files (movingai.com/benchmarks/formats.html): `.map` grids
/// ('.', 'G', 'S' passable; anything else blocked) and `.map.scen` scenario lists.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

namespace orchard::planner::io {

struct MovingAiMap {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> blocked;  ///< row-major, row = the file's line, x fastest
};

struct MovingAiScenario {
  int bucket = 0;
  Eigen::Vector2i start{0, 0};  ///< (x = column, y = line)
  Eigen::Vector2i goal{0, 0};
  double optimal_length = 0.0;  ///< with diagonal sqrt(2) and no corner cutting
  int map_width = 0;             ///< the map size the scenario line declares
  int map_height = 0;
  int line = 0;                  ///< line in the scenario file (for errors)
};

/// Largest width or height accepted (the benchmark maps are at most 1024).
inline constexpr int kMaxMovingAiSide = 1 << 14;

/// Throws std::runtime_error naming the file and line.
MovingAiMap read_movingai_map(const std::string& path);
/// Reads a scenario file; every start and goal must lie inside the size its line declares, and
/// the optimal length must be finite and non-negative. Throws std::runtime_error naming the
/// file and line.
std::vector<MovingAiScenario> read_movingai_scenarios(const std::string& path);
/// The same, also checked against the map they are for (size, and start/goal in bounds), so a
/// planner is never handed a cell outside its grid. Throws std::runtime_error naming file, line.
std::vector<MovingAiScenario> read_movingai_scenarios(const std::string& path,
                                                      const MovingAiMap& map);

}  // namespace orchard::planner::io
