# orchard::agilex_protocol: the pure AgileX V2 frame codec (also linked by tools/sim).
add_library(orchard_agilex_protocol agilex_protocol.cpp)
add_library(orchard::agilex_protocol ALIAS orchard_agilex_protocol)
orchard_target_options(orchard_agilex_protocol)
target_include_directories(orchard_agilex_protocol PUBLIC "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>")

# orchard::firmware_drivers: CAN transports, NMEA parser, serial port, e-stop.
add_library(orchard_firmware_drivers
  can_transport.cpp chassis.cpp estop.cpp gnss_fix.cpp nmea_parser.cpp serial_port.cpp)
add_library(orchard::firmware_drivers ALIAS orchard_firmware_drivers)
orchard_target_options(orchard_firmware_drivers)
target_link_libraries(orchard_firmware_drivers
  PUBLIC orchard::agilex_protocol orchard::common Threads::Threads
  PRIVATE PkgConfig::gpiod)

orchard_add_gtest(firmware_agilex_protocol_test
  SOURCES tests/agilex_protocol_test.cpp LIBS orchard::agilex_protocol)
orchard_add_gtest(firmware_can_transport_test
  SOURCES tests/can_transport_test.cpp LIBS orchard::firmware_drivers)
orchard_add_gtest(firmware_nmea_parser_test
  SOURCES tests/nmea_parser_test.cpp LIBS orchard::firmware_drivers nlohmann_json::nlohmann_json)
if(TARGET firmware_nmea_parser_test)
  target_compile_definitions(firmware_nmea_parser_test PRIVATE
    ORCHARD_NMEA_DIALECT_DIR="${CMAKE_CURRENT_SOURCE_DIR}/tests/data")
endif()
orchard_add_gtest(firmware_serial_port_test
  SOURCES tests/serial_port_test.cpp LIBS orchard::firmware_drivers util)
orchard_add_gtest(firmware_estop_chassis_test
  SOURCES tests/estop_chassis_test.cpp LIBS orchard::firmware_drivers)
