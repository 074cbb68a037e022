# The mapper on the simulated vineyard (tools/vineyard): the product must not depend on its test
# world, so what needs both lives here. The test world is generated in-process (no LCM).
if(NOT TARGET orchard::vineyard)
  return()
endif()

orchard_add_gtest(mapping_vineyard_test
  SOURCES vineyard_slam_test.cpp
  LIBS orchard::mapping_core orchard::vineyard
  TIMEOUT 240)

if(ORCHARD_BUILD_BENCHMARKS)
  # The paper's Table 1 on the simulated inspection loop (prints; never a test).
  add_executable(mapping_vineyard_eval vineyard_eval.cpp)
  orchard_target_options(mapping_vineyard_eval)
  target_link_libraries(mapping_vineyard_eval PRIVATE
    orchard::mapping_core orchard::vineyard CLI11::CLI11)
  target_compile_definitions(mapping_vineyard_eval PRIVATE
    ORCHARD_TEST_DATA_DIR="${ORCHARD_TEST_DATA_DIR}")
endif()

# orchard-grid-score: a mapped grid against the vineyard world it came from (rebuilt from its
# seed), per class and per post/trunk; a figure for mapping/bench/grid_bench.sh, not a test.
add_executable(orchard-grid-score grid_score.cpp)
orchard_target_options(orchard-grid-score)
target_link_libraries(orchard-grid-score PRIVATE orchard::mapping_grid orchard::vineyard_io
  orchard::common CLI11::CLI11 nlohmann_json::nlohmann_json)
