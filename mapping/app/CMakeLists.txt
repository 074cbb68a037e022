# orchard-mapper: thin executable over orchard::mapping_app (config, offline and online runs).
add_library(orchard_mapping_app STATIC
  mapper_config.cpp frame_convert.cpp progress.cpp trajectory_eval.cpp scan_store.cpp offline.cpp online.cpp grid_run.cpp)
add_library(orchard::mapping_app ALIAS orchard_mapping_app)
orchard_target_options(orchard_mapping_app)
target_link_libraries(orchard_mapping_app
  PUBLIC orchard::mapping_core orchard::mapping_io orchard::mapping_grid orchard::common
         orchard::description orchard::lcm_types orchard::lcm_adapt nlohmann_json::nlohmann_json
         spdlog::spdlog)

add_executable(orchard-mapper main.cpp)
orchard_target_options(orchard-mapper)
target_link_libraries(orchard-mapper PRIVATE orchard::mapping_app CLI11::CLI11)
install(TARGETS orchard-mapper RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

if(ORCHARD_BUILD_TESTS)
  orchard_add_gtest(mapping_app_test
    SOURCES tests/mapper_config_test.cpp tests/app_test.cpp tests/online_test.cpp
            tests/scan_store_test.cpp
    LIBS orchard::mapping_app
    TIMEOUT 300)
  add_dependencies(mapping_app_test orchard-mapper)
endif()
