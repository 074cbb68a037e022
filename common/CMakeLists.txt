# orchard::common: geometry, Path, geodesy, config, clocks, logging, PNG raster, Cairo plots.
pkg_check_modules(cairo REQUIRED IMPORTED_TARGET cairo)
add_library(orchard_common
  atomic_file.cpp config.cpp geodesy.cpp grid_map.cpp image.cpp logging.cpp map_server_io.cpp ouster_metadata.cpp path.cpp plot.cpp)
add_library(orchard::common ALIAS orchard_common)
orchard_target_options(orchard_common)
target_include_directories(orchard_common PUBLIC "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>")
target_link_libraries(orchard_common
  PUBLIC Eigen3::Eigen yaml-cpp spdlog::spdlog
  PRIVATE GeographicLib::GeographicLib PkgConfig::libpng PkgConfig::cairo
          nlohmann_json::nlohmann_json)

add_subdirectory(tests)
