orchard_add_gtest(orchard_common_test
  SOURCES atomic_file_test.cpp path_test.cpp geodesy_test.cpp config_test.cpp image_test.cpp angles_test.cpp
          plot_test.cpp
    grid_map_test.cpp map_server_io_test.cpp
          ouster_metadata_test.cpp
  LIBS orchard::common GeographicLib::GeographicLib nlohmann_json::nlohmann_json)
