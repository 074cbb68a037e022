# The pure library's tests link it alone: a file, YAML or PNG dependency would not link.
find_package(ZLIB REQUIRED)  # an independent CRC-32 for crc32_test
orchard_add_gtest(orchard_common_test
  SOURCES path_test.cpp geodesy_test.cpp angles_test.cpp grid_map_test.cpp clock_test.cpp
          crc32_test.cpp datum_test.cpp enum_names_test.cpp
  LIBS orchard::common_core GeographicLib::GeographicLib ZLIB::ZLIB)
orchard_add_gtest(orchard_common_io_test
  SOURCES atomic_file_test.cpp config_test.cpp image_test.cpp plot_test.cpp map_server_io_test.cpp
          ouster_metadata_test.cpp logging_test.cpp stop_signals_test.cpp path_csv_test.cpp
  LIBS orchard::common_io nlohmann_json::nlohmann_json spdlog::spdlog)
