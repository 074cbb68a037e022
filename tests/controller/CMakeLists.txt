# End to end: orchard-controller against the simulator's parts inside the test (pseudo-terminal
# NMEA receiver, unix-CAN AgileX chassis, plant), driven over LCM.
if(TARGET orchard-controller)
  orchard_add_gtest(controller_e2e_test
    SOURCES chassis_double.cpp controller_e2e_test.cpp
    LIBS orchard::sim_io orchard::agilex_protocol orchard::common orchard::lcm_types orchard::lcm_adapt
         orchard::test_support_lcm
    TIMEOUT 180)
  target_compile_definitions(controller_e2e_test PRIVATE
    ORCHARD_CONTROLLER_EXE="$<TARGET_FILE:orchard-controller>")
  add_dependencies(controller_e2e_test orchard-controller)
  orchard_add_gtest(controller_bringup_test
    SOURCES chassis_double.cpp bringup_e2e_test.cpp
    LIBS orchard::sim_io orchard::agilex_protocol orchard::firmware_drivers orchard::common
    TIMEOUT 120)
  target_compile_definitions(controller_bringup_test PRIVATE
    ORCHARD_CONTROLLER_EXE="$<TARGET_FILE:orchard-controller>"
    ORCHARD_SIM_EXE="$<TARGET_FILE:orchard-sim>")
  add_dependencies(controller_bringup_test orchard-controller orchard-sim)
endif()
