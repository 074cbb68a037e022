# orchard::replay_core: pure replay algorithms (plant identification, re-scoring, closed-loop
# re-simulation, gain sweep) on RunLog values; orchard::replay: the LCM event-log reader and
# decoder and the report writers; orchard-replay: the executable.
pkg_check_modules(nlopt_cxx REQUIRED IMPORTED_TARGET nlopt_cxx)
add_library(orchard_replay_core
  run_log.cpp signal.cpp nelder_mead.cpp identify.cpp identify_slip.cpp gnss_noise.cpp
  score.cpp resim.cpp sweep.cpp infer_gains.cpp bounded_minimize.cpp)
add_library(orchard::replay_core ALIAS orchard_replay_core)
orchard_target_options(orchard_replay_core)
target_link_libraries(orchard_replay_core
  PUBLIC orchard::common_core orchard::sim orchard::eval orchard::firmware_core Eigen3::Eigen
  PRIVATE Threads::Threads PkgConfig::nlopt_cxx)

add_library(orchard_replay lcm_decode.cpp report.cpp plots.cpp replay_config.cpp mcap_export.cpp)
add_library(orchard::replay ALIAS orchard_replay)
orchard_target_options(orchard_replay)
target_link_libraries(orchard_replay PUBLIC orchard::replay_core orchard::lcm_log orchard::foxglove
  orchard::common_io PRIVATE orchard::controller_config orchard::lcm_types orchard::lcm_adapt)

orchard_add_gtest(orchard_replay_test
  SOURCES tests/lcm_decode_test.cpp tests/identify_test.cpp tests/resim_test.cpp
          tests/pipeline_test.cpp tests/synthetic_run.cpp tests/report_test.cpp
          tests/bounded_minimize_test.cpp
  LIBS orchard::replay orchard::replay_core orchard::sim orchard::lcm_types orchard::lcm_adapt
       orchard::controller_config)

orchard_add_program(orchard-replay INSTALL
  SOURCES app/main.cpp app/commands.cpp app/export_mcap_command.cpp
  LIBS orchard::replay orchard::controller_config CLI11::CLI11 spdlog::spdlog)
install(PROGRAMS ${CMAKE_CURRENT_SOURCE_DIR}/../record.sh DESTINATION ${CMAKE_INSTALL_BINDIR}
        RENAME orchard-record)

orchard_add_benchmark(orchard_replay_bench
  SOURCES bench/replay_bench.cpp tests/synthetic_run.cpp
  LIBS orchard::replay orchard::replay_core orchard::lcm_types orchard::lcm_adapt)

orchard_add_benchmark(orchard_tuner_compare OWN_MAIN
  SOURCES bench/tuner_compare.cpp tests/synthetic_run.cpp
  LIBS orchard::replay orchard::replay_core orchard::lcm_types orchard::lcm_adapt)
