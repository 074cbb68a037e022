# The test-support library: test paths, child processes and LCM waits for every test.
#   orchard::test_support      unique per-test directories, child processes (the mission's
#                              process guard) and commands. No LCM: core tests link it too.
#   orchard::test_support_lcm  an LCM listener thread, the latest message of a channel and waits
#                              for it with a timeout (cross-process tests); TestKey, a signing
#                              key file of the test's own and its signer.
#   tests/support/shipped_config.hpp, error_of.hpp (header only): the shipped config/ files as a
#                              front door's ConfigFiles; the message of the error a call throws.
add_library(orchard_test_support test_dir.cpp child.cpp)
add_library(orchard::test_support ALIAS orchard_test_support)
orchard_target_options(orchard_test_support)
target_include_directories(orchard_test_support PUBLIC "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>")
target_link_libraries(orchard_test_support PUBLIC orchard::process_group GTest::gtest)
target_sources(orchard_test_support PRIVATE wait.cpp)  # waits on a condition or a log line

add_library(orchard_test_support_lcm lcm_wait.cpp test_key.cpp)
add_library(orchard::test_support_lcm ALIAS orchard_test_support_lcm)
orchard_target_options(orchard_test_support_lcm)
target_link_libraries(orchard_test_support_lcm PUBLIC orchard::test_support PkgConfig::lcm
                      orchard::lcm_adapt Threads::Threads)

orchard_add_gtest(orchard_test_support_test
  SOURCES tests/test_dir_test.cpp tests/child_test.cpp tests/lcm_wait_test.cpp
          tests/shipped_config_test.cpp tests/error_of_test.cpp
  LIBS orchard::test_support_lcm orchard::lcm_types)
