# orchard::eval: the Table 2 statistics (pure), and orchard-eval (LCM log -> table + PNG plots).
add_library(orchard_eval tracking_stats.cpp)
add_library(orchard::eval ALIAS orchard_eval)
orchard_target_options(orchard_eval)
target_link_libraries(orchard_eval PUBLIC orchard::common)

orchard_add_gtest(orchard_eval_test
  SOURCES tests/tracking_stats_test.cpp
  LIBS orchard::eval)
