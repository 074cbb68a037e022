# The mission runner: one command runs the simulated orchard mission end to end.
add_library(orchard_mission process_group.cpp mission_link.cpp mission_report.cpp mission_steps.cpp)
add_library(orchard::mission ALIAS orchard_mission)
orchard_target_options(orchard_mission)
target_include_directories(orchard_mission PUBLIC "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>")
target_link_libraries(orchard_mission PUBLIC orchard::common PRIVATE orchard::lcm_types orchard::lcm_adapt
                      nlohmann_json::nlohmann_json)

add_executable(orchard-mission mission_main.cpp)
orchard_target_options(orchard-mission)
target_link_libraries(orchard-mission PRIVATE orchard::mission CLI11::CLI11)
install(TARGETS orchard-mission RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

orchard_add_gtest(orchard_mission_test
  SOURCES tests/process_group_test.cpp
  LIBS orchard::mission)
