# Cross-process: orchard-sim + orchard-controller recorded by tools/record.sh, replayed by
# orchard-replay (score, identify, tune), and the CLI's bad-input behaviour.
find_program(ORCHARD_LCM_LOGGER lcm-logger)
if(TARGET orchard-sim AND TARGET orchard-controller AND TARGET orchard-replay
   AND ORCHARD_LCM_LOGGER)
  orchard_add_gtest(replay_sim_test
    SOURCES sim_replay_test.cpp
    LIBS orchard::replay orchard::replay_core orchard::eval orchard::sim orchard::lcm_types orchard::lcm_adapt
         orchard::test_support_lcm yaml-cpp
    TIMEOUT 300)
  target_compile_definitions(replay_sim_test PRIVATE
    ORCHARD_SIM_EXE="$<TARGET_FILE:orchard-sim>"
    ORCHARD_CONTROLLER_EXE="$<TARGET_FILE:orchard-controller>"
    ORCHARD_REPLAY_EXE="$<TARGET_FILE:orchard-replay>")
  add_dependencies(replay_sim_test orchard-sim orchard-controller orchard-replay)
endif()
