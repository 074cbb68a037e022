# Benchmarks of the SLAM pipeline (print figures; never run as tests).
add_executable(mapping_core_kitti_bench kitti_bench.cpp)
orchard_target_options(mapping_core_kitti_bench)
target_link_libraries(mapping_core_kitti_bench PRIVATE orchard::mapping_core CLI11::CLI11)
target_compile_definitions(mapping_core_kitti_bench PRIVATE
  ORCHARD_TEST_DATA_DIR="${ORCHARD_TEST_DATA_DIR}")

# The vineyard evaluation (it needs tools/vineyard) is tests/mapping/vineyard_eval.cpp.
