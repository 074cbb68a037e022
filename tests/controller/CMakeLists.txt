# End to end: orchard-controller against a pseudo-terminal NMEA feeder and a unix-CAN chassis
# double (both inside the test), driven over LCM.
if(TARGET orchard-controller)
  orchard_add_gtest(controller_e2e_test
    SOURCES chassis_double.cpp controller_e2e_test.cpp
    LIBS orchard::agilex_protocol orchard::common orchard::lcm_types util
    TIMEOUT 180)
  target_compile_definitions(controller_e2e_test PRIVATE
    ORCHARD_CONTROLLER_EXE="$<TARGET_FILE:orchard-controller>")
  add_dependencies(controller_e2e_test orchard-controller)
endif()
