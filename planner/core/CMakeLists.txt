# orchard::planner_core: cost map, A*, line of sight, field lanes, row detection, headland
# turns, G2 Bezier smoothing, speed profile, coverage. No files, no LCM, no printing.
add_library(orchard_planner_core
  astar.cpp bezier.cpp cost_map.cpp coverage.cpp field.cpp headland_turn.cpp synthetic_vineyard.cpp
  line_of_sight.cpp planner.cpp polyline_repair.cpp reasons.cpp row_detection.cpp smoothing.cpp
  speed_profile.cpp)
add_library(orchard::planner_core ALIAS orchard_planner_core)
orchard_target_options(orchard_planner_core)
target_link_libraries(orchard_planner_core PUBLIC orchard::common_core Eigen3::Eigen)

add_subdirectory(tests)
