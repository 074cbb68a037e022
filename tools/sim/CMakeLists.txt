# orchard::sim: the pure simulation models (vehicle plant, RTK receiver, NMEA, chassis
# behaviour, scenario, test paths); orchard::sim_io: pseudo-terminal, unix CAN endpoint, YAML;
# orchard-sim: the simulated robot as a process.
add_library(orchard_sim
  vehicle_plant.cpp rtk_receiver.cpp nmea_writer.cpp scenario.cpp test_paths.cpp chassis_sim.cpp)
add_library(orchard::sim ALIAS orchard_sim)
orchard_target_options(orchard_sim)
target_link_libraries(orchard_sim PUBLIC orchard::common Eigen3::Eigen PRIVATE orchard::agilex_protocol)

orchard_add_gtest(orchard_sim_test
  SOURCES tests/vehicle_plant_test.cpp tests/rtk_receiver_test.cpp tests/nmea_writer_test.cpp
          tests/scenario_test.cpp tests/test_paths_test.cpp tests/chassis_sim_test.cpp
  LIBS orchard::sim orchard::common orchard::agilex_protocol)

orchard_add_gtest(orchard_sim_contract_test
  SOURCES tests/nmea_controller_parse_test.cpp
  LIBS orchard::sim orchard::firmware_drivers)
