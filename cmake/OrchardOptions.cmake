# The one place that sets the project's compile options for its own targets.
#   orchard_target_options(<target>)
#   orchard_target_options(<target> [GTEST])
# With ORCHARD_PCH (default ON) the target's C++ units reuse a precompiled header of the
# standard library and Eigen (cmake/pch/orchard_pch.hpp; with GTEST also gtest.h), built once
# per kind of target by orchard_pch_owners(): libraries (-fPIC), executables (-fPIE) and gtest
# binaries. Measured on a gtest unit of the planner: 4.7 s -> 2.3-3.3 s of CPU.
function(orchard_base_options target)
  target_compile_features(${target} PUBLIC cxx_std_20)
  set_target_properties(${target} PROPERTIES CXX_EXTENSIONS OFF POSITION_INDEPENDENT_CODE ON)
  # -pthread everywhere (glib's pkg-config flags bring it to the LCM units anyway): one set of
  # predefined macros (_REENTRANT) for every unit, so the shared precompiled headers fit all.
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wno-psabi -pthread)
  if(ORCHARD_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

function(orchard_target_options target)
  cmake_parse_arguments(ARG "GTEST" "" "" ${ARGN})
  orchard_base_options(${target})
  if(NOT ORCHARD_PCH)
    return()
  endif()
  # CMake adds -Winvalid-pch: a unit whose flags do not match its PCH says so and compiles
  # without it (slower, never wrong), rather than failing a -Werror build.
  # GCC 12 loses the system-header status of code read from a PCH, so its known false
  # positives about libstdc++'s own inlined code (-Warray-bounds in std::string's operator+)
  # surface in our units: with the PCH these middle-end warnings are shown, not fatal.
  target_compile_options(${target} PRIVATE $<$<COMPILE_LANGUAGE:CXX>:-Wno-error=invalid-pch
                         -Wno-error=array-bounds -Wno-error=stringop-overflow
                         -Wno-error=stringop-overread -Wno-error=restrict>)
  get_target_property(type ${target} TYPE)
  if(ARG_GTEST)
    target_precompile_headers(${target} REUSE_FROM orchard_pch_test)
  elseif(type STREQUAL "EXECUTABLE")
    target_precompile_headers(${target} REUSE_FROM orchard_pch_exe)
  elseif(type MATCHES "^(STATIC_LIBRARY|SHARED_LIBRARY|OBJECT_LIBRARY|MODULE_LIBRARY)$")
    target_precompile_headers(${target} REUSE_FROM orchard_pch_lib)
  endif()
endfunction()

# The three precompiled-header owners (see orchard_target_options); called once from the top
# CMakeLists after the dependencies are found. Each is compiled with the same options as the
# targets that reuse its PCH, which GCC checks (a mismatch only costs the speed-up).
function(orchard_pch_owners)
  if(NOT ORCHARD_PCH)
    return()
  endif()
  set(dir "${PROJECT_SOURCE_DIR}/cmake/pch")
  add_library(orchard_pch_lib STATIC "${dir}/pch_owner.cpp")
  add_executable(orchard_pch_exe "${dir}/pch_owner_main.cpp")
  foreach(owner orchard_pch_lib orchard_pch_exe)
    orchard_base_options(${owner})
    target_link_libraries(${owner} PRIVATE Eigen3::Eigen)
    target_precompile_headers(${owner} PRIVATE "$<$<COMPILE_LANGUAGE:CXX>:${dir}/orchard_pch.hpp>")
  endforeach()
  if(ORCHARD_BUILD_TESTS)
    add_executable(orchard_pch_test "${dir}/pch_owner_test.cpp")
    orchard_base_options(orchard_pch_test)
    target_link_libraries(orchard_pch_test PRIVATE Eigen3::Eigen GTest::gtest
                          GTest::gtest_main)
    target_precompile_headers(orchard_pch_test PRIVATE
                              "$<$<COMPILE_LANGUAGE:CXX>:${dir}/orchard_pch_test.hpp>")
  endif()
endfunction()

# orchard_add_gtest(<name> SOURCES ... LIBS ...): a gtest binary beside its code, discovered
# test by test, with the shared data folder as a compile definition. Every test links
# orchard::test_support (tests/support: a directory of each test's own, child processes).
# PROGRAMS names executable targets the test runs: each `orchard-x-y` is built first and its
# path comes in as the compile definition ORCHARD_X_Y_EXE.
function(orchard_add_gtest name)
  if(NOT ORCHARD_BUILD_TESTS)
    return()
  endif()
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;LIBS;LABELS;PROGRAMS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  orchard_target_options(${name} GTEST)
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} orchard::test_support GTest::gtest
                        GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    ORCHARD_TEST_DATA_DIR="${ORCHARD_TEST_DATA_DIR}"
    ORCHARD_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    ORCHARD_BINARY_DIR="${PROJECT_BINARY_DIR}")
  foreach(program IN LISTS ARG_PROGRAMS)
    string(TOUPPER "${program}" define)
    string(MAKE_C_IDENTIFIER "${define}_EXE" define)
    target_compile_definitions(${name} PRIVATE ${define}="$<TARGET_FILE:${program}>")
    add_dependencies(${name} ${program})
  endforeach()
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 120)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${ARG_TIMEOUT}
                       LABELS "${ARG_LABELS}")
endfunction()

# orchard_add_program(<name> SOURCES ... LIBS ... [INSTALL]): an executable of the project with
# its compile options, linking LIBS privately; INSTALL puts it in the install tree's bin folder.
function(orchard_add_program name)
  cmake_parse_arguments(ARG "INSTALL" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  orchard_target_options(${name})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  if(ARG_INSTALL)
    install(TARGETS ${name} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  endif()
endfunction()

# orchard_add_benchmark(<name> SOURCES ... LIBS ... [OWN_MAIN]): a benchmark binary (not a
# test), built with ORCHARD_BUILD_BENCHMARKS, the shared data folder as a compile definition. A
# Google Benchmark binary by default; OWN_MAIN: a program of its own that prints its figures.
function(orchard_add_benchmark name)
  if(NOT ORCHARD_BUILD_BENCHMARKS)
    return()
  endif()
  cmake_parse_arguments(ARG "OWN_MAIN" "" "SOURCES;LIBS" ${ARGN})
  if(NOT ARG_OWN_MAIN)
    list(APPEND ARG_LIBS benchmark::benchmark)
  endif()
  orchard_add_program(${name} SOURCES ${ARG_SOURCES} LIBS ${ARG_LIBS})
  target_compile_definitions(${name} PRIVATE ORCHARD_TEST_DATA_DIR="${ORCHARD_TEST_DATA_DIR}")
endfunction()
