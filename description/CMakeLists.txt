# orchard::description: robot.yaml + site.yaml, read by every program, and the --set front door.
add_library(orchard_description description.cpp robot.cpp site.cpp)
add_library(orchard::description ALIAS orchard_description)
orchard_target_options(orchard_description)
target_link_libraries(orchard_description PUBLIC orchard::common)

# cli.hpp (header only) needs CLI11, which every executable links already.
orchard_add_gtest(description_test
  SOURCES tests/description_test.cpp tests/cli_test.cpp LIBS orchard::description CLI11::CLI11)
