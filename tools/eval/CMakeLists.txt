# orchard::eval: the Table 2 statistics (pure); orchard::eval_io: the report, PNG plots and
# LCM log reading (path CSV files are common/path_csv.hpp); orchard-eval: LCM log -> Table 2 + plots.
add_library(orchard_eval tracking_stats.cpp table2_report.cpp)
add_library(orchard::eval ALIAS orchard_eval)
orchard_target_options(orchard_eval)
target_link_libraries(orchard_eval PUBLIC orchard::common_core)

add_library(orchard_eval_io tracking_plots.cpp lcm_run_log.cpp)
add_library(orchard::eval_io ALIAS orchard_eval_io)
orchard_target_options(orchard_eval_io)
target_link_libraries(orchard_eval_io PUBLIC orchard::eval orchard::common
  PRIVATE orchard::lcm_types orchard::lcm_log orchard::lcm_adapt)

orchard_add_program(orchard-eval INSTALL SOURCES main.cpp
  LIBS orchard::eval_io CLI11::CLI11 spdlog::spdlog)

orchard_add_gtest(orchard_eval_test
  SOURCES tests/tracking_stats_test.cpp tests/table2_report_test.cpp tests/eval_io_test.cpp
  LIBS orchard::eval_io orchard::lcm_types orchard::lcm_adapt
  PROGRAMS orchard-eval)
