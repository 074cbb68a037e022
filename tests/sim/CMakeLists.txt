# Cross-process: orchard-sim and orchard-controller as separate processes over LCM (loopback,
# a port per test), a pseudo-terminal (NMEA) and a unix CAN endpoint (AgileX frames).
if(TARGET orchard-sim AND TARGET orchard-controller)
  orchard_add_gtest(sim_controller_test
    SOURCES sim_controller_test.cpp
    LIBS orchard::eval orchard::sim orchard::lcm_types orchard::lcm_adapt orchard::test_support_lcm
    TIMEOUT 240)
  target_compile_definitions(sim_controller_test PRIVATE
    ORCHARD_SIM_EXE="$<TARGET_FILE:orchard-sim>"
    ORCHARD_CONTROLLER_EXE="$<TARGET_FILE:orchard-controller>")
  add_dependencies(sim_controller_test orchard-sim orchard-controller)
endif()
if(TARGET orchard-sim AND TARGET orchard-controller)
  add_test(NAME sim_clock_stall
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/clock_stall_test.sh
                   $<TARGET_FILE:orchard-sim> $<TARGET_FILE:orchard-controller> ${PROJECT_SOURCE_DIR})
  set_tests_properties(sim_clock_stall PROPERTIES TIMEOUT 60)
endif()
