# orchard::mapping_io: the mapper's inputs and outputs (KITTI, PCD, Ouster pcap, LCM logs,
# trajectories). PCL and LCM stay inside the .cpp files.
find_package(PCL 1.13 REQUIRED COMPONENTS common io)
find_package(PkgConfig REQUIRED)
pkg_check_modules(libpcap IMPORTED_TARGET libpcap)

add_library(orchard_mapping_io
  lidar_frame.cpp
  pcap_udp_reader.cpp
  ouster_packet.cpp
  ouster_frame.cpp
  ouster_pcap_source.cpp
  kitti_source.cpp
  pcd_io.cpp
  pcd_header.cpp
  lcm_convert.cpp
  lcm_log_source.cpp
  trajectory_io.cpp
  grid_files.cpp)
add_library(orchard::mapping_io ALIAS orchard_mapping_io)
orchard_target_options(orchard_mapping_io)
target_link_libraries(orchard_mapping_io
  PUBLIC orchard::common orchard::lcm_types orchard::lcm_adapt orchard::mapping_grid Eigen3::Eigen
  PRIVATE orchard::lcm_log)
if(TARGET PkgConfig::libpcap)
  target_link_libraries(orchard_mapping_io PRIVATE PkgConfig::libpcap)
else()
  find_library(PCAP_LIBRARY pcap REQUIRED)
  target_link_libraries(orchard_mapping_io PRIVATE ${PCAP_LIBRARY})
endif()
target_include_directories(orchard_mapping_io SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(orchard_mapping_io PRIVATE ${PCL_DEFINITIONS})
target_link_libraries(orchard_mapping_io PRIVATE ${PCL_LIBRARIES})

if(ORCHARD_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(ORCHARD_BUILD_BENCHMARKS AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt")
  add_subdirectory(bench)
endif()
