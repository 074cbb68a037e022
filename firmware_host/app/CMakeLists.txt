# orchard::controller_config: the controller's YAML + `--set` loading alone (no LCM, no I/O
# threads), so that tools (orchard-replay) read controller.yaml without the controller's bridge.
add_library(orchard_controller_config controller_config.cpp)
add_library(orchard::controller_config ALIAS orchard_controller_config)
orchard_target_options(orchard_controller_config)
target_link_libraries(orchard_controller_config PUBLIC orchard::firmware_rt orchard::description
  PRIVATE yaml-cpp)

# orchard::firmware_app: LCM converters and bridge, I/O threads; orchard-controller.
add_library(orchard_firmware_app io_threads.cpp lcm_bridge.cpp lcm_convert.cpp sim_clock_link.cpp)
add_library(orchard::firmware_app ALIAS orchard_firmware_app)
orchard_target_options(orchard_firmware_app)
target_link_libraries(orchard_firmware_app
  PUBLIC orchard::controller_config orchard::firmware_rt orchard::lcm_types orchard::lcm_adapt
         orchard::description yaml-cpp)

# orchard::bringup: check-gnss / check-can / check-estop (statistics pure, adapters thin).
add_library(orchard_bringup bringup_stats.cpp bringup_checks.cpp)
add_library(orchard::bringup ALIAS orchard_bringup)
orchard_target_options(orchard_bringup)
target_link_libraries(orchard_bringup PUBLIC orchard::controller_config orchard::firmware_drivers
  PRIVATE CLI11::CLI11)

add_executable(orchard-controller main.cpp)
orchard_target_options(orchard-controller)
target_link_libraries(orchard-controller PRIVATE orchard::firmware_app orchard::bringup CLI11::CLI11 spdlog::spdlog)
if(TARGET PkgConfig::systemd)
  target_link_libraries(orchard-controller PRIVATE PkgConfig::systemd)
  target_compile_definitions(orchard-controller PRIVATE ORCHARD_HAVE_SYSTEMD=1)
endif()
install(TARGETS orchard-controller RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

orchard_add_gtest(firmware_controller_config_test
  SOURCES tests/controller_config_test.cpp LIBS orchard::controller_config)
orchard_add_gtest(firmware_bringup_test
  SOURCES tests/bringup_test.cpp LIBS orchard::bringup)
orchard_add_gtest(firmware_app_test
  SOURCES tests/lcm_convert_test.cpp tests/sim_clock_link_test.cpp LIBS orchard::firmware_app)

# --check-config is what an operator runs before starting the unit: it must fail on a NaN that
# every range check would let through, and on a directory given as the config file.
add_test(NAME controller_check_config_refuses_nan
         COMMAND orchard-controller --check-config -c ${PROJECT_SOURCE_DIR}/config/controller.yaml
                 --set safety.gnss_timeout_s=.nan)
set_tests_properties(controller_check_config_refuses_nan PROPERTIES WILL_FAIL TRUE)
add_test(NAME controller_check_config_refuses_nan_message
         COMMAND orchard-controller --check-config -c ${PROJECT_SOURCE_DIR}/config/controller.yaml
                 --set safety.gnss_timeout_s=.nan)
set_tests_properties(controller_check_config_refuses_nan_message PROPERTIES
  PASS_REGULAR_EXPRESSION "key 'safety.gnss_timeout_s': expected a finite number")
add_test(NAME controller_check_config_refuses_directory
         COMMAND orchard-controller --check-config -c ${PROJECT_SOURCE_DIR}/config)
set_tests_properties(controller_check_config_refuses_directory PROPERTIES
  PASS_REGULAR_EXPRESSION "it is a directory")
