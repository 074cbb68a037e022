# orchard::firmware_app: config, LCM converters and bridge, I/O threads; orchard-controller.
add_library(orchard_firmware_app controller_config.cpp io_threads.cpp lcm_bridge.cpp lcm_convert.cpp)
add_library(orchard::firmware_app ALIAS orchard_firmware_app)
orchard_target_options(orchard_firmware_app)
target_link_libraries(orchard_firmware_app
  PUBLIC orchard::firmware_rt orchard::lcm_types yaml-cpp)

add_executable(orchard-controller main.cpp)
orchard_target_options(orchard-controller)
target_link_libraries(orchard-controller PRIVATE orchard::firmware_app CLI11::CLI11 spdlog::spdlog)
if(TARGET PkgConfig::systemd)
  target_link_libraries(orchard-controller PRIVATE PkgConfig::systemd)
  target_compile_definitions(orchard-controller PRIVATE ORCHARD_HAVE_SYSTEMD=1)
endif()
install(TARGETS orchard-controller RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

orchard_add_gtest(firmware_app_test
  SOURCES tests/controller_config_test.cpp tests/lcm_convert_test.cpp
  LIBS orchard::firmware_app)
