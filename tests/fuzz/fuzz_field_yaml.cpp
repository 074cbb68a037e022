// A field description (vine rows) as the planner reads it.
#include "common/config.hpp"
#include "planner/io/field_io.hpp"
#include "tests/fuzz/fuzz_support.hpp"

#include <cmath>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const auto f = orchard::planner::io::parse_field_yaml(
        std::string(orchard::fuzz::as_text(data, size)), "field.yaml");
    if (f.rows.size() < 2) __builtin_trap();
    for (const auto& r : f.rows) {
      if (r.points_m.size() < 2) __builtin_trap();
      for (const auto& p : r.points_m) {
        if (!std::isfinite(p.x()) || !std::isfinite(p.y())) __builtin_trap();
      }
    }
  } catch (const orchard::common::ConfigError&) {
  }
  return 0;
}
