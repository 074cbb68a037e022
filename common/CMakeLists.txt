# orchard::common_core: pure values and math: angles, SE2, clocks, Path, geodesy, occupancy
# grids. No files, no YAML, no logging: what every core links.
add_library(orchard_common_core crc32.cpp datum.cpp geodesy.cpp grid_map.cpp path.cpp)
add_library(orchard::common_core ALIAS orchard_common_core)
orchard_target_options(orchard_common_core)
target_include_directories(orchard_common_core PUBLIC "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>")
target_link_libraries(orchard_common_core PUBLIC Eigen3::Eigen PRIVATE GeographicLib::GeographicLib)

# orchard::common_io: the edges: the atomic file writer, config (YAML + `--set`), logging set-up,
# PNG raster and Cairo plots, map_server files, Ouster metadata files, path CSV files, stop signals. For apps and adapters,
# never for a core.
pkg_check_modules(cairo REQUIRED IMPORTED_TARGET cairo)
add_library(orchard_common_io
  atomic_file.cpp config.cpp image.cpp logging.cpp map_server_io.cpp ouster_metadata.cpp path_csv.cpp
  plot.cpp stop_signals.cpp)
add_library(orchard::common_io ALIAS orchard_common_io)
orchard_target_options(orchard_common_io)
target_link_libraries(orchard_common_io
  PUBLIC orchard::common_core yaml-cpp  # common/config.hpp includes yaml-cpp
  PRIVATE spdlog::spdlog PkgConfig::libpng PkgConfig::cairo nlohmann_json::nlohmann_json)

# orchard::common: both, with yaml-cpp and spdlog as before the split, for targets that have
# not chosen yet (apps, adapters, tools).
add_library(orchard_common INTERFACE)
add_library(orchard::common ALIAS orchard_common)
target_link_libraries(orchard_common INTERFACE orchard::common_core orchard::common_io yaml-cpp
                      spdlog::spdlog)

add_subdirectory(tests)
