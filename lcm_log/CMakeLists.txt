# orchard::lcm_log: the project's one LCM event-log reader (streaming, byte offsets of damage,
# resynchronisation) and writer of the same format. No liblcm log reading anywhere.
add_library(orchard_lcm_log event_log.cpp)
add_library(orchard::lcm_log ALIAS orchard_lcm_log)
orchard_target_options(orchard_lcm_log)
target_include_directories(orchard_lcm_log PUBLIC "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>")

if(ORCHARD_BUILD_TESTS)
  orchard_add_gtest(orchard_lcm_log_test
    SOURCES tests/event_log_test.cpp tests/event_log_reader_test.cpp
    LIBS orchard::lcm_log orchard::lcm_types)
endif()
