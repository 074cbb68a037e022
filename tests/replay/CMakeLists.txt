# Cross-process: orchard-sim + orchard-controller recorded by tools/record.sh, replayed by
# orchard-replay (score, identify, tune), and the CLI's bad-input behaviour.
find_program(ORCHARD_LCM_LOGGER lcm-logger)
if(TARGET orchard-sim AND TARGET orchard-controller AND TARGET orchard-replay
   AND ORCHARD_LCM_LOGGER)
  orchard_add_gtest(replay_sim_test
    SOURCES sim_replay_test.cpp
    LIBS orchard::replay orchard::replay_core orchard::eval orchard::sim orchard::lcm_types orchard::lcm_adapt
         orchard::test_support_lcm yaml-cpp
    PROGRAMS orchard-sim orchard-controller orchard-replay
    TIMEOUT 300)
endif()
