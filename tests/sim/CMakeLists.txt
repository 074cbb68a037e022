# Cross-process: orchard-sim and orchard-controller as separate processes over LCM (loopback,
# a port per test), a pseudo-terminal (NMEA) and a unix CAN endpoint (AgileX frames).
if(TARGET orchard-sim AND TARGET orchard-controller)
  orchard_add_gtest(sim_controller_test
    SOURCES sim_controller_test.cpp
    LIBS orchard::eval orchard::sim orchard::lcm_types orchard::lcm_adapt orchard::test_support_lcm
    PROGRAMS orchard-sim orchard-controller
    TIMEOUT 240)
endif()
if(TARGET orchard-sim AND TARGET orchard-controller)
  add_test(NAME sim_clock_stall
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/clock_stall_test.sh
                   $<TARGET_FILE:orchard-sim> $<TARGET_FILE:orchard-controller> ${PROJECT_SOURCE_DIR})
  set_tests_properties(sim_clock_stall PROPERTIES TIMEOUT 60)
endif()
