# orchard::lcm_adapt: every LCM message <-> core value conversion, validated before decode
# (sizes against Limits, then lcm-gen decode inside a try, then finiteness/frames/arc length);
# chunked path delivery (PathSender, PathAssembler) and grid delivery (GridSender,
# GridAssembler); per-channel reject counters.
add_library(orchard_lcm_adapt STATIC
  chunk_layout.cpp convert.cpp decode.cpp grid_chunks.cpp path_chunks.cpp path_sender.cpp reject_counters.cpp
  signing.cpp sim_time.cpp wire.cpp)
add_library(orchard::lcm_adapt ALIAS orchard_lcm_adapt)
orchard_target_options(orchard_lcm_adapt)
target_include_directories(orchard_lcm_adapt PUBLIC "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>")
target_link_libraries(orchard_lcm_adapt PUBLIC orchard::lcm_types orchard::common
  PRIVATE PkgConfig::sodium)

find_package(ZLIB REQUIRED)  # an independent CRC-32 for grid_chunks_test
orchard_add_gtest(orchard_lcm_adapt_test
  SOURCES tests/decode_test.cpp tests/convert_test.cpp tests/path_chunks_test.cpp
          tests/grid_chunks_test.cpp tests/sim_time_test.cpp tests/signing_test.cpp
          tests/chunk_layout_test.cpp tests/paced_publish_test.cpp
  LIBS orchard::lcm_adapt ZLIB::ZLIB)

orchard_add_benchmark(orchard_path_delivery_bench OWN_MAIN SOURCES bench/path_delivery_bench.cpp
  LIBS orchard::lcm_adapt Threads::Threads)
orchard_add_benchmark(orchard_signing_bench OWN_MAIN SOURCES bench/signing_bench.cpp
  LIBS orchard::lcm_adapt)
