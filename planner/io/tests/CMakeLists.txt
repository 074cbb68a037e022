orchard_add_gtest(orchard_planner_io_test
  SOURCES field_io_test.cpp grid_io_test.cpp movingai_astar_test.cpp path_io_test.cpp
  LIBS orchard::planner_io  nlohmann_json::nlohmann_json
  TIMEOUT 300)
