// A map_server map: its YAML and its PGM image (split2: YAML first). The YAML may name any
// image; the PGM is written as map.pgm beside it, which the seeds name.
#include "common/map_server_io.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto [yaml, pgm] = orchard::fuzz::split2(data, size);
  const std::string yaml_path = orchard::fuzz::write_scratch("map.yaml", yaml);
  orchard::fuzz::write_scratch("map.pgm", pgm);
  try {
    const orchard::common::OccupancyGrid g = orchard::common::read_map_server(yaml_path);
    if (g.width <= 0 || g.height <= 0 ||
        g.cells.size() != static_cast<std::size_t>(g.width) * static_cast<std::size_t>(g.height)) {
      __builtin_trap();  // a grid that was accepted must be whole
    }
  } catch (const std::runtime_error&) {  // MapIoError, ConfigError: the expected refusals
  }
  return 0;
}
