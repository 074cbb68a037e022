# orchard::firmware_core: pure pursuit, speed control, safety, state machine. No I/O.
add_library(orchard_firmware_core
  controller.cpp lateral_lqr.cpp path_progress.cpp pure_pursuit.cpp safety.cpp speed_control.cpp state_estimator.cpp)
add_library(orchard::firmware_core ALIAS orchard_firmware_core)
orchard_target_options(orchard_firmware_core)
target_link_libraries(orchard_firmware_core PUBLIC orchard::common_core Eigen3::Eigen)

orchard_add_gtest(firmware_pure_pursuit_test
  SOURCES tests/pure_pursuit_test.cpp tests/pure_pursuit_loop_test.cpp LIBS orchard::firmware_core)
orchard_add_gtest(firmware_controller_test
  SOURCES tests/controller_test.cpp LIBS orchard::firmware_core)
orchard_add_gtest(firmware_safety_test SOURCES tests/safety_test.cpp LIBS orchard::firmware_core)
orchard_add_gtest(firmware_path_progress_test
  SOURCES tests/path_progress_test.cpp LIBS orchard::firmware_core)
orchard_add_gtest(firmware_estimator_test
  SOURCES tests/state_estimator_test.cpp tests/lateral_lqr_test.cpp LIBS orchard::firmware_core)
