# orchard::planner_io: grid files (map_server via common, MRPT .gridmap), field YAML, Moving AI
# benchmark files, path GeoJSON/PNG (the path CSV is common's).
find_package(mrpt-maps REQUIRED)
add_library(orchard_planner_io
  field_io.cpp grid_io.cpp movingai.cpp mrpt_grid.cpp path_io.cpp)
add_library(orchard::planner_io ALIAS orchard_planner_io)
orchard_target_options(orchard_planner_io)
target_link_libraries(orchard_planner_io
  PUBLIC orchard::planner_core orchard::common mrpt::maps
  PRIVATE nlohmann_json::nlohmann_json)
target_include_directories(orchard_planner_io SYSTEM PUBLIC /usr/include/suitesparse)

add_subdirectory(tests)
