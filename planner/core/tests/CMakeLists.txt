orchard_add_gtest(orchard_planner_core_test
  SOURCES astar_test.cpp bezier_test.cpp cost_map_test.cpp field_test.cpp line_of_sight_test.cpp
    planner_test.cpp smoothing_test.cpp speed_profile_test.cpp headland_turn_test.cpp
    polyline_repair_test.cpp reasons_test.cpp
  LIBS orchard::planner_core 
  TIMEOUT 300)
