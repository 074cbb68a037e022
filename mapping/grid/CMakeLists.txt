# orchard::mapping_grid: the 2D navigation grid from keyframes (MRPT COccupancyGridMap2D inside),
# the MRPT gridmap as bytes and the comparison with a true grid. No files: mapping/io writes them.
find_package(mrpt-maps REQUIRED)

add_library(orchard_mapping_grid navigation_grid.cpp grid_compare.cpp)
add_library(orchard::mapping_grid ALIAS orchard_mapping_grid)
orchard_target_options(orchard_mapping_grid)
target_include_directories(orchard_mapping_grid SYSTEM PRIVATE /usr/include/suitesparse)
target_link_libraries(orchard_mapping_grid
  PUBLIC orchard::common Eigen3::Eigen
  PRIVATE mrpt::maps)

if(ORCHARD_BUILD_TESTS)
  orchard_add_gtest(mapping_grid_test
    SOURCES tests/navigation_grid_test.cpp tests/grid_compare_test.cpp
    LIBS orchard::mapping_grid orchard::common mrpt::maps)
  target_include_directories(mapping_grid_test SYSTEM PRIVATE /usr/include/suitesparse)
endif()
if(ORCHARD_BUILD_BENCHMARKS)
  orchard_add_benchmark(mapping_grid_bench SOURCES bench/grid_bench.cpp
    LIBS orchard::mapping_grid orchard::common mrpt::maps)
  target_include_directories(mapping_grid_test SYSTEM PRIVATE /usr/include/suitesparse)
endif()
