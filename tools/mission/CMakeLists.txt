# The mission runner: one command runs the simulated orchard mission end to end.
add_library(orchard_mission process_group.cpp)
add_library(orchard::mission ALIAS orchard_mission)
orchard_target_options(orchard_mission)
target_include_directories(orchard_mission PUBLIC "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>")

orchard_add_gtest(orchard_mission_test
  SOURCES tests/process_group_test.cpp
  LIBS orchard::mission)
