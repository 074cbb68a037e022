# orchard::foxglove: the MCAP writer (zstd/lz4 chunks, indexes, summary) and the converters
# from orchard LCM messages to Foxglove's well-known schemas (JSON), shared by
# `orchard-replay export-mcap` and `orchard-foxglove-bridge`.
pkg_check_modules(libzstd REQUIRED IMPORTED_TARGET libzstd)
pkg_check_modules(liblz4 REQUIRED IMPORTED_TARGET liblz4)

add_library(orchard_foxglove mcap_writer.cpp schemas.cpp lcm_to_foxglove.cpp)
add_library(orchard::foxglove ALIAS orchard_foxglove)
orchard_target_options(orchard_foxglove)
target_link_libraries(orchard_foxglove
  PUBLIC orchard::common nlohmann_json::nlohmann_json
  PRIVATE orchard::lcm_types orchard::lcm_adapt PkgConfig::libzstd PkgConfig::liblz4)

orchard_add_gtest(orchard_foxglove_test
  SOURCES tests/mcap_writer_test.cpp tests/lcm_to_foxglove_test.cpp
  LIBS orchard::foxglove orchard::lcm_types PkgConfig::libzstd PkgConfig::liblz4)
