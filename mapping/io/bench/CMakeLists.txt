orchard_add_benchmark(mapping_io_bench SOURCES ouster_bench.cpp LIBS orchard::mapping_io)
