# orchard::vineyard: the vineyard world, ray casting, the simulated Ouster OS1 and RTK, the
# drives and the true grid (no files, no LCM); orchard::vineyard_io: config, file and LCM-log
# outputs, the generation; orchard-vineyard: the executable.
add_library(orchard_vineyard
  world.cpp raycast.cpp scene.cpp lidar.cpp drive.cpp drive_plant.cpp gnss.cpp truth_grid.cpp)
add_library(orchard::vineyard ALIAS orchard_vineyard)
orchard_target_options(orchard_vineyard)
target_link_libraries(orchard_vineyard PUBLIC orchard::common Eigen3::Eigen
  PRIVATE orchard::sim Threads::Threads)

add_library(orchard_vineyard_io
  generator_config.cpp outputs.cpp lcm_log_writer.cpp generator.cpp)
add_library(orchard::vineyard_io ALIAS orchard_vineyard_io)
orchard_target_options(orchard_vineyard_io)
target_link_libraries(orchard_vineyard_io
  PUBLIC orchard::vineyard orchard::common orchard::description
  PRIVATE orchard::lcm_types PkgConfig::lcm nlohmann_json::nlohmann_json yaml-cpp)

# Empty (the default): the real OS1-64 file under ORCHARD_TEST_DATA_DIR, worked out at every
# configure, so that setting the data folder later also moves this (a cached path did not).
set(ORCHARD_DEFAULT_OUSTER_METADATA "" CACHE FILEPATH
  "Ouster metadata JSON the vineyard generator uses when its config names none (empty: the OS1-64 file in ORCHARD_TEST_DATA_DIR)")
set(vineyard_default_metadata "${ORCHARD_DEFAULT_OUSTER_METADATA}")
if(NOT vineyard_default_metadata)
  set(vineyard_default_metadata
      "${ORCHARD_TEST_DATA_DIR}/lidar/ouster/OS-1-64_sensor_config_reduced.json")
endif()

add_executable(orchard-vineyard main.cpp)
orchard_target_options(orchard-vineyard)
target_link_libraries(orchard-vineyard PRIVATE orchard::vineyard_io CLI11::CLI11 spdlog::spdlog)
target_compile_definitions(orchard-vineyard PRIVATE
  ORCHARD_DEFAULT_OUSTER_METADATA="${vineyard_default_metadata}")
install(TARGETS orchard-vineyard RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

orchard_add_gtest(orchard_vineyard_test
  SOURCES tests/raycast_test.cpp tests/lidar_test.cpp tests/drive_test.cpp
          tests/truth_grid_test.cpp tests/generator_test.cpp tests/scene_lifetime_test.cpp
  LIBS orchard::vineyard orchard::vineyard_io orchard::lcm_types PkgConfig::lcm
  TIMEOUT 300)

orchard_add_benchmark(orchard_vineyard_bench
  SOURCES bench/vineyard_bench.cpp LIBS orchard::vineyard)

# The field YAML against the planner's reader, when the planner is part of the build.
if(TARGET orchard::planner_io)
  orchard_add_gtest(orchard_vineyard_planner_contract_test
    SOURCES tests/planner_contract_test.cpp
    LIBS orchard::vineyard orchard::vineyard_io orchard::planner_io)
endif()
