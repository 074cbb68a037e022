#pragma once
// Helpers shared by the vineyard tests.
#include <filesystem>
#include <string>

#include "common/ouster_metadata.hpp"
#include "tools/vineyard/world.hpp"

namespace orchard::vineyard::testing {

inline std::string os1_64_metadata_path() {
  return std::string(ORCHARD_TEST_DATA_DIR) + "/lidar/ouster/OS-1-64_sensor_config_reduced.json";
}
inline bool have_metadata() { return std::filesystem::exists(os1_64_metadata_path()); }

/// A world with flat level ground at z = 0 and no primitives.
inline World flat_world() {
  World w;
  w.config.ground.roughness_m = 0.0;
  w.config.ground.slope_east = 0.0;
  w.config.ground.slope_north = 0.0;
  w.ground = HeightField(w.config.ground, -50, -50, 50, 50, 1);
  w.min_m = {-50, -50};
  w.max_m = {50, 50};
  return w;
}

/// A small version of the default world (fast to build in tests).
inline WorldConfig small_world_config() {
  WorldConfig c;
  c.field.width_m = 24.0;
  c.field.length_m = 40.0;
  c.field.headland_m = 6.0;
  c.field.bins = 2;
  c.field.boundary_margin_m = 15.0;
  return c;
}

}  // namespace orchard::vineyard::testing
