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
};

/// Throws std::runtime_error naming the file and line.
MovingAiMap read_movingai_map(const std::string& path);
std::vector<MovingAiScenario> read_movingai_scenarios(const std::string& path);

}  // namespace orchard::planner::io
