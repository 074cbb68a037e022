#include "planner/io/movingai.hpp"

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
    if (key == "height") is >> m.height;
    else if (key == "width") is >> m.width;
    else if (key == "map") break;
  }
  if (m.width <= 0 || m.height <= 0) fail(path, n, "missing or invalid width/height header");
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
    int w = 0, h = 0;
    if (!(is >> s.bucket >> map >> w >> h >> s.start.x() >> s.start.y() >> s.goal.x() >> s.goal.y() >>
          s.optimal_length)) {
      fail(path, n, "expected: bucket map width height sx sy gx gy length");
    }
    out.push_back(s);
  }
  return out;
}

}  // namespace orchard::planner::io
