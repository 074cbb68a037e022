# The one place that sets the project's compile options for its own targets.
#   orchard_target_options(<target>)
function(orchard_target_options target)
  target_compile_features(${target} PUBLIC cxx_std_20)
  set_target_properties(${target} PROPERTIES CXX_EXTENSIONS OFF POSITION_INDEPENDENT_CODE ON)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wno-psabi)
  if(ORCHARD_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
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
  orchard_target_options(${name})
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

# orchard_add_benchmark(<name> SOURCES ... LIBS ...): a Google Benchmark binary (not a test).
function(orchard_add_benchmark name)
  if(NOT ORCHARD_BUILD_BENCHMARKS)
    return()
  endif()
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  orchard_target_options(${name})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE ORCHARD_TEST_DATA_DIR="${ORCHARD_TEST_DATA_DIR}")
endfunction()
