# orchard::mapping_core: the SLAM pipeline (PCL and MRPT stay inside the .cpp files).
find_package(PCL 1.13 REQUIRED COMPONENTS common kdtree registration)
find_package(mrpt-graphslam REQUIRED)
find_package(nanoflann REQUIRED)   # libnanoflann-dev: KD-trees over our own point vectors

add_library(orchard_mapping_core
  sensor_model.cpp range_image.cpp segmentation.cpp features.cpp voxel.cpp
  svd_alignment.cpp point_index.cpp ndt_icp.cpp odometry.cpp deskew.cpp
  descriptor.cpp loop_closure.cpp pose_graph.cpp back_end.cpp slam_pipeline.cpp slam_finish.cpp
  voxel_cap.cpp gnss_seed.cpp ground_tilt.cpp)
add_library(orchard::mapping_core ALIAS orchard_mapping_core)
orchard_target_options(orchard_mapping_core)
target_include_directories(orchard_mapping_core PUBLIC "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>")
target_include_directories(orchard_mapping_core SYSTEM PRIVATE ${PCL_INCLUDE_DIRS}
                           /usr/include/suitesparse)
target_compile_definitions(orchard_mapping_core PRIVATE ${PCL_DEFINITIONS})
# PCL's NDT instantiates Eigen's JacobiSVD<6x6>, where g++ 12 reports a false
# maybe-uninitialized from inside Eigen at -O2.
set_source_files_properties(ndt_icp.cpp PROPERTIES COMPILE_OPTIONS "-Wno-maybe-uninitialized")
target_link_libraries(orchard_mapping_core
  PUBLIC Eigen3::Eigen orchard::common_core
  PRIVATE ${PCL_LIBRARIES} mrpt::graphslam nanoflann::nanoflann)

if(ORCHARD_BUILD_TESTS AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/tests/CMakeLists.txt")
  add_subdirectory(tests)
endif()
if(ORCHARD_BUILD_BENCHMARKS AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt")
  add_subdirectory(bench)
endif()
