# Foxglove: orchard-replay export-mcap read back by the official mcap Python reader, and the
# live bridge checked by a Python WebSocket client (both skip cleanly without pip).
if(TARGET orchard-replay)
  add_executable(write_fixture_log write_fixture_log.cpp
                 ${PROJECT_SOURCE_DIR}/tools/replay/tests/synthetic_run.cpp)
  orchard_target_options(write_fixture_log)
  target_link_libraries(write_fixture_log PRIVATE orchard::replay orchard::replay_core
                        orchard::sim orchard::lcm_types orchard::lcm_adapt)
  add_test(NAME foxglove_mcap_readback
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mcap_readback_test.sh
                   $<TARGET_FILE:write_fixture_log> $<TARGET_FILE:orchard-replay>
                   ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
  set_tests_properties(foxglove_mcap_readback PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77)
endif()

if(TARGET orchard-foxglove-bridge AND TARGET write_fixture_log)
  add_test(NAME foxglove_bridge_live
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bridge_test.sh
                   $<TARGET_FILE:write_fixture_log> $<TARGET_FILE:orchard-foxglove-bridge>
                   ${PROJECT_SOURCE_DIR})
  set_tests_properties(foxglove_bridge_live PROPERTIES TIMEOUT 180)
endif()
