# orchard::planner_app: config file, LCM converters, service; orchard-planner executable.
add_library(orchard_planner_app STATIC commands.cpp map_datum.cpp planner_config.cpp service.cpp)
add_library(orchard::planner_app ALIAS orchard_planner_app)
orchard_target_options(orchard_planner_app)
target_link_libraries(orchard_planner_app
  PUBLIC orchard::planner_core orchard::planner_io orchard::lcm_types orchard::lcm_adapt orchard::common
    orchard::description spdlog::spdlog)

add_executable(orchard-planner main.cpp)
orchard_target_options(orchard-planner)
target_link_libraries(orchard-planner PRIVATE orchard::planner_app CLI11::CLI11 Threads::Threads)
install(TARGETS orchard-planner RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

orchard_add_gtest(orchard_planner_app_test
  SOURCES tests/planner_config_test.cpp tests/service_test.cpp tests/map_datum_test.cpp
    tests/cli_test.cpp
  LIBS orchard::planner_app GeographicLib::GeographicLib orchard::test_support_lcm
  TIMEOUT 300)
if(TARGET orchard_planner_app_test)
  add_dependencies(orchard_planner_app_test orchard-planner)
endif()

# Whole-field coverage on the grid orchard-mapper made of the default world's mapping drive
# (tests/data/default_world, regenerated with orchard-vineyard --small + orchard-mapper map).
orchard_add_gtest(orchard_planner_whole_field_test
  SOURCES tests/whole_field_test.cpp
  LIBS orchard::planner_app
  TIMEOUT 120)
if(TARGET orchard_planner_whole_field_test)
  target_compile_definitions(orchard_planner_whole_field_test PRIVATE
    ORCHARD_PLANNER_FIXTURES="${CMAKE_CURRENT_SOURCE_DIR}/tests/data"
    ORCHARD_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config"
    ORCHARD_FIXTURE_START_X=9.0 ORCHARD_FIXTURE_START_Y=4.0 ORCHARD_FIXTURE_START_YAW=1.57079633)
endif()
