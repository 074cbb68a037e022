# End to end: orchard-controller against the simulator's parts inside the test (pseudo-terminal
# NMEA receiver, unix-CAN AgileX chassis, plant), driven over LCM.
if(TARGET orchard-controller)
  orchard_add_gtest(controller_e2e_test
    SOURCES chassis_double.cpp controller_e2e_test.cpp
    LIBS orchard::sim_io orchard::agilex_protocol orchard::common orchard::lcm_types orchard::lcm_adapt
         orchard::test_support_lcm
    PROGRAMS orchard-controller
    TIMEOUT 180)
  orchard_add_gtest(controller_bringup_test
    SOURCES chassis_double.cpp bringup_e2e_test.cpp
    LIBS orchard::sim_io orchard::agilex_protocol orchard::firmware_drivers orchard::common
    PROGRAMS orchard-controller orchard-sim
    TIMEOUT 120)
endif()
