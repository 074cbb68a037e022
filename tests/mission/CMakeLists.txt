# End to end: the mission on a small world and a short route, every process a separate
# executable over LCM; the report is written, tracking is within bounds, nothing is left
# running, and the lcm-spy jar decodes every channel of the recorded logs.
if(TARGET orchard-mission)
  add_test(NAME mission_end_to_end
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mission_e2e_test.sh
                   $<TARGET_FILE:orchard-mission> ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}
                   "${ORCHARD_JAVA_CLASSPATH}")
  # Real-time processes: run alone so that CPU starvation from parallel tests cannot fail it.
  set_tests_properties(mission_end_to_end PROPERTIES TIMEOUT 900 RUN_SERIAL TRUE)
endif()
# The same mission in lockstep simulated time (--fast): the simulated clock outruns the wall.
if(TARGET orchard-mission)
  add_test(NAME mission_fast
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mission_fast_test.sh
                   $<TARGET_FILE:orchard-mission> ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
  set_tests_properties(mission_fast PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE)
endif()
