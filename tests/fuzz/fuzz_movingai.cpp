// Moving AI benchmark files: a .map grid and its .scen list (split2: map first); accepted
// scenarios must lie inside the map (the benchmark hands them to MRPT and to our A*).
#include <stdexcept>

#include "planner/io/movingai.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace orchard::planner::io;
  const auto [map_text, scen_text] = orchard::fuzz::split2(data, size);
  const std::string map_path = orchard::fuzz::write_scratch("m.map", map_text);
  const std::string scen_path = orchard::fuzz::write_scratch("m.map.scen", scen_text);
  try {
    const MovingAiMap m = read_movingai_map(map_path);
    if (m.blocked.size() != static_cast<std::size_t>(m.width) * static_cast<std::size_t>(m.height)) {
      __builtin_trap();
    }
    for (const MovingAiScenario& s : read_movingai_scenarios(scen_path, m)) {
      for (const auto& p : {s.start, s.goal}) {
        if (p.x() < 0 || p.y() < 0 || p.x() >= m.width || p.y() >= m.height) __builtin_trap();
        (void)m.blocked[static_cast<std::size_t>(p.y()) * m.width + p.x()];
      }
    }
  } catch (const std::runtime_error&) {
  }
  return 0;
}
