# Test and benchmark support: the synthetic vineyard grid generator.
add_library(orchard_planner_testing STATIC synthetic_vineyard.cpp)
add_library(orchard::planner_testing ALIAS orchard_planner_testing)
orchard_target_options(orchard_planner_testing)
target_link_libraries(orchard_planner_testing PUBLIC orchard::planner_core)
