# orchard-foxglove-bridge: LCM -> Foxglove WebSocket protocol (websocketpp + Boost.Asio from
# Debian). websocketpp 0.8 is not valid C++20 (template-ids on constructors), so the protocol
# and transport form a small C++17 library whose header hides websocketpp.
find_package(Boost REQUIRED)
find_path(WEBSOCKETPP_INCLUDE_DIR websocketpp/server.hpp REQUIRED)

add_library(orchard_foxglove_ws ws_protocol.cpp ws_server.cpp)
add_library(orchard::foxglove_ws ALIAS orchard_foxglove_ws)
target_compile_features(orchard_foxglove_ws PUBLIC cxx_std_17)
set_target_properties(orchard_foxglove_ws PROPERTIES CXX_STANDARD 17 CXX_EXTENSIONS OFF
                      POSITION_INDEPENDENT_CODE ON)
target_compile_options(orchard_foxglove_ws PRIVATE -Wall -Wextra -Wpedantic)
if(ORCHARD_WERROR)
  target_compile_options(orchard_foxglove_ws PRIVATE -Werror)
endif()
target_include_directories(orchard_foxglove_ws PUBLIC "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>")
target_include_directories(orchard_foxglove_ws SYSTEM PRIVATE ${WEBSOCKETPP_INCLUDE_DIR})
target_link_libraries(orchard_foxglove_ws
  PRIVATE Boost::headers nlohmann_json::nlohmann_json Threads::Threads)

add_library(orchard_foxglove_bridge bridge.cpp)
add_library(orchard::foxglove_bridge ALIAS orchard_foxglove_bridge)
orchard_target_options(orchard_foxglove_bridge)
target_link_libraries(orchard_foxglove_bridge
  PUBLIC orchard::foxglove orchard::foxglove_ws PRIVATE orchard::description orchard::lcm_types)

orchard_add_program(orchard-foxglove-bridge INSTALL SOURCES main.cpp
  LIBS orchard::foxglove_bridge orchard::description orchard::lcm_types CLI11::CLI11 spdlog::spdlog)

orchard_add_gtest(orchard_foxglove_bridge_test
  SOURCES tests/ws_protocol_test.cpp tests/bridge_test.cpp
  LIBS orchard::foxglove_bridge orchard::lcm_types nlohmann_json::nlohmann_json)
