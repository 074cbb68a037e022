find_package(mrpt-maps REQUIRED)
orchard_add_gtest(mapping_io_test
  SOURCES ouster_test.cpp pcap_udp_reader_test.cpp lidar_frame_test.cpp kitti_pcd_test.cpp
          lcm_log_source_test.cpp grid_files_test.cpp pcd_header_test.cpp datum_files_test.cpp
  LIBS orchard::mapping_io orchard::common mrpt::maps GeographicLib::GeographicLib)
target_include_directories(mapping_io_test SYSTEM PRIVATE /usr/include/suitesparse)
