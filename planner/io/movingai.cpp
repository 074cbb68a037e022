#include "planner/io/movingai.hpp"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace orchard::planner::io {
namespace {

[[noreturn]] void fail(const std::string& path, int line, const std::string& what) {
  throw std::runtime_error(path + ":" + std::to_string(line) + ": " + what);
}

}  // namespace

MovingAiMap read_movingai_map(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open Moving AI map");
  MovingAiMap m;
  std::string line, key;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    std::istringstream is(line);
    is >> key;
    if (key == "height" && !(is >> m.height)) fail(path, n, "height is not a number");
    if (key == "width" && !(is >> m.width)) fail(path, n, "width is not a number");
    if (key == "map") break;
  }
  if (m.width <= 0 || m.height <= 0) fail(path, n, "missing or invalid width/height header");
  if (m.width > kMaxMovingAiSide || m.height > kMaxMovingAiSide) {
    fail(path, n, "map " + std::to_string(m.width) + "x" + std::to_string(m.height) +
                      " is larger than " + std::to_string(kMaxMovingAiSide) + " cells a side");
  }
  m.blocked.assign(static_cast<std::size_t>(m.width) * m.height, 1);
  for (int y = 0; y < m.height; ++y) {
    if (!std::getline(in, line)) fail(path, n, "expected " + std::to_string(m.height) + " grid lines");
    ++n;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (static_cast<int>(line.size()) < m.width) fail(path, n, "grid line shorter than width");
    for (int x = 0; x < m.width; ++x) {
      const char c = line[x];
      m.blocked[static_cast<std::size_t>(y) * m.width + x] = !(c == '.' || c == 'G' || c == 'S');
    }
  }
  return m;
}

std::vector<MovingAiScenario> read_movingai_scenarios(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open Moving AI scenario file");
  std::vector<MovingAiScenario> out;
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty() || line.rfind("version", 0) == 0) continue;
    std::istringstream is(line);
    MovingAiScenario s;
    std::string map;
    if (!(is >> s.bucket >> map >> s.map_width >> s.map_height >> s.start.x() >> s.start.y() >>
          s.goal.x() >> s.goal.y() >> s.optimal_length)) {
      fail(path, n, "expected: bucket map width height sx sy gx gy length");
    }
    s.line = n;
    if (s.map_width <= 0 || s.map_height <= 0) fail(path, n, "map width and height must be positive");
    for (const auto& [name, p] : {std::pair{"start", s.start}, {"goal", s.goal}}) {
      if (p.x() < 0 || p.y() < 0 || p.x() >= s.map_width || p.y() >= s.map_height) {
        fail(path, n, std::string(name) + " (" + std::to_string(p.x()) + ", " +
                          std::to_string(p.y()) + ") is outside the " + std::to_string(s.map_width) +
                          "x" + std::to_string(s.map_height) + " map");
      }
    }
    if (!std::isfinite(s.optimal_length) || s.optimal_length < 0.0) {
      fail(path, n, "optimal length must be a finite number >= 0");
    }
    out.push_back(s);
  }
  return out;
}

std::vector<MovingAiScenario> read_movingai_scenarios(const std::string& path,
                                                      const MovingAiMap& map) {
  std::vector<MovingAiScenario> out = read_movingai_scenarios(path);
  for (const MovingAiScenario& s : out) {
    if (s.map_width != map.width || s.map_height != map.height) {
      fail(path, s.line, "scenario is for a " + std::to_string(s.map_width) + "x" +
                             std::to_string(s.map_height) + " map, the map is " +
                             std::to_string(map.width) + "x" + std::to_string(map.height));
    }
  }
  return out;
}

}  // namespace orchard::planner::io
