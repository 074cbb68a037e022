# orchard::process_group: child processes in groups of their own, stopped with their groups.
# The project's one process guard (the mission's children; tests/support for the tests).
add_library(orchard_process_group process_group.cpp)
add_library(orchard::process_group ALIAS orchard_process_group)
orchard_target_options(orchard_process_group)
target_include_directories(orchard_process_group PUBLIC "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>")

# The mission runner: one command runs the simulated orchard mission end to end.
add_library(orchard_mission mission_link.cpp mission_report.cpp mission_steps.cpp)
add_library(orchard::mission ALIAS orchard_mission)
orchard_target_options(orchard_mission)
target_include_directories(orchard_mission PUBLIC "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>")
target_link_libraries(orchard_mission PUBLIC orchard::common orchard::process_group PRIVATE orchard::lcm_types orchard::lcm_adapt
                      nlohmann_json::nlohmann_json)

add_executable(orchard-mission mission_main.cpp)
orchard_target_options(orchard-mission)
target_link_libraries(orchard-mission PRIVATE orchard::mission CLI11::CLI11)
install(TARGETS orchard-mission RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

orchard_add_gtest(orchard_mission_test
  SOURCES tests/process_group_test.cpp tests/mission_report_test.cpp
  LIBS orchard::mission)
# The LCM conversation against a planner and a controller played by the test.
orchard_add_gtest(orchard_mission_link_test
  SOURCES tests/mission_link_test.cpp
  LIBS orchard::mission orchard::test_support_lcm orchard::lcm_types orchard::lcm_adapt)
# SIGKILL of a real orchard-mission mid-drive: its children end by themselves (issue 15).
orchard_add_gtest(orchard_mission_kill_test
  SOURCES tests/mission_kill_test.cpp
  LIBS orchard::test_support_lcm orchard::lcm_types
  TIMEOUT 900)
if(TARGET orchard_mission_kill_test)
  add_dependencies(orchard_mission_kill_test orchard-mission)
endif()
