# orchard::firmware_rt: the fixed-rate loop, lock-free hand-offs, OS real-time set-up.
add_library(orchard_firmware_rt control_loop.cpp loop_clock.cpp rt_setup.cpp sensor_inputs.cpp)
add_library(orchard::firmware_rt ALIAS orchard_firmware_rt)
orchard_target_options(orchard_firmware_rt)
target_link_libraries(orchard_firmware_rt
  PUBLIC orchard::firmware_core orchard::firmware_drivers Threads::Threads)

orchard_add_gtest(firmware_handoff_test SOURCES tests/handoff_test.cpp LIBS orchard::firmware_rt)
orchard_add_gtest(firmware_control_loop_test
  SOURCES tests/control_loop_test.cpp LIBS orchard::firmware_rt)
orchard_add_gtest(firmware_loop_clock_test
  SOURCES tests/loop_clock_test.cpp LIBS orchard::firmware_rt)
orchard_add_gtest(firmware_no_alloc_test SOURCES tests/no_alloc_test.cpp LIBS orchard::firmware_rt)
orchard_add_gtest(firmware_rt_setup_test SOURCES tests/rt_setup_test.cpp LIBS orchard::firmware_rt)
orchard_add_gtest(firmware_sensor_inputs_test
  SOURCES tests/sensor_inputs_test.cpp LIBS orchard::firmware_rt)

orchard_add_benchmark(firmware_cycle_bench SOURCES bench/cycle_bench.cpp LIBS orchard::firmware_rt)
orchard_add_benchmark(firmware_jitter_bench OWN_MAIN SOURCES bench/jitter_bench.cpp
  LIBS orchard::firmware_rt CLI11::CLI11)
orchard_add_benchmark(firmware_mode_bench OWN_MAIN SOURCES bench/mode_bench.cpp
  LIBS orchard::firmware_core CLI11::CLI11)
