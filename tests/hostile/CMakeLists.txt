# Hostile packets and 10^6-sample path delivery against the real processes (issues 15 and 12).
if(TARGET orchard-controller AND TARGET orchard-planner AND TARGET orchard-mapper)
  orchard_add_gtest(hostile_input_test
    SOURCES ../controller/chassis_double.cpp hostile_input_test.cpp
    LIBS orchard::lcm_adapt orchard::sim_io orchard::agilex_protocol orchard::common util
         orchard::test_support_lcm
    PROGRAMS orchard-controller orchard-planner orchard-mapper
    TIMEOUT 120)
  target_include_directories(hostile_input_test PRIVATE "${PROJECT_SOURCE_DIR}")
endif()
