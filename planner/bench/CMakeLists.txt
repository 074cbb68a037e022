# Side-by-side benchmarks (ours beside MRPT's PlannerSimple2D); prints a table, not a test.
find_package(mrpt-nav QUIET)
if(NOT ORCHARD_BUILD_BENCHMARKS OR NOT mrpt-nav_FOUND)
  return()
endif()
add_executable(orchard_planner_bench planner_bench.cpp)
orchard_target_options(orchard_planner_bench)
target_link_libraries(orchard_planner_bench PRIVATE orchard::planner_core orchard::planner_io
   mrpt::nav)
target_include_directories(orchard_planner_bench SYSTEM PRIVATE /usr/include/suitesparse)
target_compile_definitions(orchard_planner_bench PRIVATE ORCHARD_TEST_DATA_DIR="${ORCHARD_TEST_DATA_DIR}")
