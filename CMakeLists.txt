cmake_minimum_required(VERSION 3.22)
# RelWithDebInfo (tools/build.sh's default) keeps line tables only (-g1): a backtrace still
# names function, file and line, and a cold build (CI, a fresh robot) compiles about a third
# faster than with full variable info. For a gdb session with locals, configure with
# -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g -DNDEBUG".
set(CMAKE_C_FLAGS_RELWITHDEBINFO "-O2 -g1 -DNDEBUG" CACHE STRING "C flags for RelWithDebInfo")
set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O2 -g1 -DNDEBUG" CACHE STRING "C++ flags for RelWithDebInfo")
project(orchard_nav VERSION 0.1.0 LANGUAGES C CXX)

# Options -------------------------------------------------------------------------------------
option(ORCHARD_BUILD_TESTS "Build the unit and cross-process tests" ON)
option(ORCHARD_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(ORCHARD_WERROR "Treat warnings as errors (CI)" OFF)
option(ORCHARD_PCH "Precompiled headers for the standard library, Eigen and gtest (faster cold builds)" ON)
# libFuzzer targets in tests/fuzz (clang only, a separate build folder): every target of the
# project is built with ASan + UBSan and the fuzzer's coverage instrumentation.
option(ORCHARD_FUZZ "Build the libFuzzer targets (clang; ASan + UBSan)" OFF)
if(ORCHARD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "ORCHARD_FUZZ needs clang (CC=clang-14 CXX=clang++-14)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
set(ORCHARD_TEST_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data"
    CACHE PATH "Real recordings used by tests (skipped when absent)")
get_filename_component(ORCHARD_TEST_DATA_DIR "${ORCHARD_TEST_DATA_DIR}" ABSOLUTE)

list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake" "/usr/share/cmake/geographiclib")
include(GNUInstallDirs)
include(OrchardOptions)

# Dependencies (all from Debian packages; nothing is downloaded) ------------------------------
find_package(Threads REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(spdlog REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(GeographicLib REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(lcm REQUIRED IMPORTED_TARGET lcm)
pkg_check_modules(gpiod REQUIRED IMPORTED_TARGET libgpiod)
pkg_check_modules(systemd IMPORTED_TARGET libsystemd)
pkg_check_modules(libpng REQUIRED IMPORTED_TARGET libpng)
pkg_check_modules(sodium REQUIRED IMPORTED_TARGET libsodium)
find_program(LCM_GEN lcm-gen REQUIRED)
find_package(Java COMPONENTS Development)

if(NOT TARGET GeographicLib::GeographicLib)
  add_library(GeographicLib::GeographicLib INTERFACE IMPORTED)
  target_include_directories(GeographicLib::GeographicLib SYSTEM INTERFACE
                             ${GeographicLib_INCLUDE_DIRS})
  target_link_libraries(GeographicLib::GeographicLib INTERFACE ${GeographicLib_LIBRARIES})
endif()

if(ORCHARD_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()
if(ORCHARD_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()
orchard_pch_owners()

# The design card's folders -------------------------------------------------------------------
add_subdirectory(lcm_types)
add_subdirectory(lcm_log)
add_subdirectory(common)
add_subdirectory(lcm_adapt)
add_subdirectory(description)
add_subdirectory(firmware_host)
add_subdirectory(planner)
add_subdirectory(mapping)
add_subdirectory(tools)
if(ORCHARD_BUILD_TESTS)
  add_subdirectory(tests)
endif()

install(DIRECTORY config/ DESTINATION ${CMAKE_INSTALL_DATADIR}/orchard/config)
