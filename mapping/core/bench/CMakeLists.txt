# Benchmarks of the SLAM pipeline (print figures; never run as tests).
add_executable(mapping_core_kitti_bench kitti_bench.cpp)
orchard_target_options(mapping_core_kitti_bench)
target_link_libraries(mapping_core_kitti_bench PRIVATE orchard::mapping_core CLI11::CLI11)
target_compile_definitions(mapping_core_kitti_bench PRIVATE
  ORCHARD_TEST_DATA_DIR="${ORCHARD_TEST_DATA_DIR}")

# tools/ is added after mapping/, so test for the folder, not the target.
if(EXISTS "${PROJECT_SOURCE_DIR}/tools/vineyard/CMakeLists.txt")
  add_executable(mapping_core_vineyard_eval vineyard_eval.cpp)
  orchard_target_options(mapping_core_vineyard_eval)
  target_link_libraries(mapping_core_vineyard_eval PRIVATE
    orchard::mapping_core orchard::vineyard CLI11::CLI11)
  target_compile_definitions(mapping_core_vineyard_eval PRIVATE
    ORCHARD_TEST_DATA_DIR="${ORCHARD_TEST_DATA_DIR}")
endif()
