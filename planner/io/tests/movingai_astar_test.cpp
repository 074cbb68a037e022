#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "planner/core/astar.hpp"
#include "planner/core/tests/grid_path_check.hpp"
#include "planner/io/movingai.hpp"
#include "tests/support/test_dir.hpp"

namespace orchard::planner {
namespace {

using testing::expect_valid_path;

namespace fs = std::filesystem;

class MovingAi : public ::testing::TestWithParam<const char*> {};

TEST_P(MovingAi, EveryScenarioOptimal) {
  const fs::path dir = fs::path(ORCHARD_TEST_DATA_DIR) / "movingai";
  const fs::path map_file = dir / GetParam();
  if (!fs::exists(map_file)) GTEST_SKIP() << "no Moving AI data at " << map_file;
  const io::MovingAiMap m = io::read_movingai_map(map_file.string());
  const auto scen = io::read_movingai_scenarios(map_file.string() + ".scen", m);
  ASSERT_FALSE(scen.empty());
  const SearchGrid g{m.width, m.height, m.blocked, {}};
  for (bool jps : {false, true}) {
  AStar astar(AStarConfig{.use_cost = false, .turn_penalty = 0.0, .jump_points = jps});
  int optimal = 0;
  for (const auto& s : scen) {
    const GridPathResult r = astar.plan(g, s.start, s.goal);
    ASSERT_TRUE(r.found) << r.reason;
    EXPECT_NEAR(r.length_cells, s.optimal_length, 1e-3) << s.start.transpose() << " -> " << s.goal.transpose();
    EXPECT_NEAR(r.cost, r.length_cells, 1e-9);
    optimal += std::abs(r.length_cells - s.optimal_length) <= 1e-3;
    expect_valid_path(r, m.blocked, m.width);
  }
  EXPECT_EQ(optimal, static_cast<int>(scen.size())) << (jps ? "jump point search" : "A*");
  }
}

INSTANTIATE_TEST_SUITE_P(SharedData, MovingAi,
                         ::testing::Values("den204d.map", "maze-100-1.map", "room-100-10.map"));

TEST(MovingAiFiles, BadFilesNameTheLine) {
  const test_support::TestDir dir;
  const fs::path p = dir / "bad.map";
  {
    std::ofstream(p) << "type octile\nheight 3\nwidth 4\nmap\n....\n..\n";
  }
  try {
    io::read_movingai_map(p.string());
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(":6:"), std::string::npos) << e.what();
  }
  fs::remove(p);
}

// The probe: a scenario outside the map segfaulted the benchmark inside MRPT. Every
// out-of-range cell, a size that is not the map's and a map header too large to allocate are
// refused with the file and line.
TEST(MovingAiFiles, ScenariosOutsideTheMapAreRefused) {
  const fs::path dir = fs::temp_directory_path() / ("orchard_movingai_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string map = (dir / "m.map").string(), scen = map + ".scen";
  std::ofstream(map) << "type octile\nheight 3\nwidth 4\nmap\n....\n....\n....\n";
  const io::MovingAiMap m = io::read_movingai_map(map);
  auto error_of = [&](const std::string& lines, bool with_map) {
    std::ofstream(scen) << "version 1\n" << lines;
    try {
      if (with_map) io::read_movingai_scenarios(scen, m);
      else io::read_movingai_scenarios(scen);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error_of("0 m.map 4 3 0 0 3 2 3.8\n", true), "");
  EXPECT_EQ(error_of("0 m.map 4 3 0 0 3 2 3.8\n0 m.map 4 3 0 0 4 2 4\n", false),
            scen + ":3: goal (4, 2) is outside the 4x3 map");
  EXPECT_EQ(error_of("0 m.map 4 3 -1 0 3 2 4\n", false), scen + ":2: start (-1, 0) is outside the 4x3 map");
  EXPECT_EQ(error_of("0 m.map 400 300 0 0 300 200 380\n", true),
            scen + ":2: scenario is for a 400x300 map, the map is 4x3");
  EXPECT_NE(error_of("0 m.map 4 3 0 0 3 2 nan\n", false).find(":2:"), std::string::npos);
  EXPECT_NE(error_of("0 m.map 4 3 0 0 3 2 -1\n", false).find("optimal length"), std::string::npos);
  std::ofstream(map) << "type octile\nheight 100000\nwidth 100000\nmap\n";
  EXPECT_THROW(io::read_movingai_map(map), std::runtime_error);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace orchard::planner
