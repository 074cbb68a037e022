# orchard::sim: the pure simulation models (vehicle plant, RTK receiver, NMEA, chassis
# behaviour, scenario, test paths); orchard::sim_io: pseudo-terminal, unix CAN endpoint, YAML;
# orchard-sim: the simulated robot as a process.
add_library(orchard_sim
  vehicle_plant.cpp rtk_receiver.cpp nmea_writer.cpp nmea_capture.cpp scenario.cpp test_paths.cpp
  chassis_sim.cpp)
add_library(orchard::sim ALIAS orchard_sim)
orchard_target_options(orchard_sim)
target_link_libraries(orchard_sim PUBLIC orchard::common_core Eigen3::Eigen PRIVATE orchard::agilex_protocol)

orchard_add_gtest(orchard_sim_test
  SOURCES tests/vehicle_plant_test.cpp tests/rtk_receiver_test.cpp tests/nmea_writer_test.cpp
          tests/scenario_test.cpp tests/test_paths_test.cpp tests/chassis_sim_test.cpp
          tests/nmea_capture_test.cpp
  LIBS orchard::sim orchard::common orchard::agilex_protocol)

orchard_add_gtest(orchard_sim_contract_test
  SOURCES tests/nmea_controller_parse_test.cpp
  LIBS orchard::sim orchard::firmware_drivers)

add_library(orchard_sim_io sim_config.cpp sim_world.cpp sim_io.cpp)
add_library(orchard::sim_io ALIAS orchard_sim_io)
orchard_target_options(orchard_sim_io)
target_link_libraries(orchard_sim_io PUBLIC orchard::sim orchard::common orchard::description PRIVATE util)

add_executable(orchard-sim main.cpp sim_loop.cpp)
orchard_target_options(orchard-sim)
target_link_libraries(orchard-sim PRIVATE orchard::sim_io orchard::lcm_types CLI11::CLI11 spdlog::spdlog)
install(TARGETS orchard-sim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

orchard_add_gtest(orchard_sim_io_test
  SOURCES tests/sim_world_test.cpp tests/sim_io_test.cpp tests/sim_config_test.cpp
  LIBS orchard::sim_io orchard::agilex_protocol orchard::firmware_drivers)

# The controller core in-process against the simulated robot (experiment, re-simulation).
add_library(orchard_sim_closed_loop closed_loop.cpp experiment_matrix.cpp)
add_library(orchard::sim_closed_loop ALIAS orchard_sim_closed_loop)
orchard_target_options(orchard_sim_closed_loop)
target_link_libraries(orchard_sim_closed_loop
  PUBLIC orchard::sim_io orchard::firmware_core orchard::eval
  PRIVATE orchard::firmware_drivers orchard::firmware_rt)

add_executable(orchard-sim-experiment experiment_main.cpp)
orchard_target_options(orchard-sim-experiment)
target_link_libraries(orchard-sim-experiment PRIVATE orchard::sim_closed_loop orchard::eval_io
  CLI11::CLI11 spdlog::spdlog)
install(TARGETS orchard-sim-experiment RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

orchard_add_gtest(orchard_sim_closed_loop_test
  SOURCES tests/closed_loop_test.cpp tests/estimator_consistency_test.cpp
  LIBS orchard::sim_closed_loop)

add_executable(orchard-sim-drive drive_main.cpp)
orchard_target_options(orchard-sim-drive)
target_link_libraries(orchard-sim-drive PRIVATE orchard::sim orchard::eval_io orchard::lcm_types
                      orchard::lcm_adapt
  CLI11::CLI11 spdlog::spdlog)
install(TARGETS orchard-sim-drive RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(PROGRAMS run-table2.sh DESTINATION ${CMAKE_INSTALL_BINDIR} RENAME orchard-run-table2)

orchard_add_benchmark(orchard_sim_bench SOURCES bench/sim_bench.cpp LIBS orchard::sim_closed_loop)
