# Fuzzing (issue 15 part 6). Each fuzz_<name>.cpp defines LLVMFuzzerTestOneInput for one reader
# of outside input.
#  - ORCHARD_FUZZ=ON (clang-14, a separate build folder; see tests/fuzz/README.md): fuzz_<name>
#    libFuzzer executables under ASan + UBSan; tests/fuzz/run_fuzz.sh fuzzes them for a set time.
#  - Otherwise (the normal gcc build): fuzz_<name>_regress, the same entry point linked into a
#    runner that replays the seed corpus once, as the ctest fuzz_regress_<name>.
set(fuzz_targets nmea agilex map_server field_yaml movingai kitti pcd ouster lcm_log config lcm_messages)
set(fuzz_libs_nmea orchard::firmware_drivers)
set(fuzz_libs_agilex orchard::agilex_protocol)
set(fuzz_libs_map_server orchard::common)
# The planner's two readers are compiled in directly: the fuzz build then needs no planner core.
set(fuzz_srcs_field_yaml ${PROJECT_SOURCE_DIR}/planner/io/field_io.cpp)
set(fuzz_libs_field_yaml orchard::common Eigen3::Eigen)
set(fuzz_srcs_movingai ${PROJECT_SOURCE_DIR}/planner/io/movingai.cpp)
set(fuzz_libs_movingai Eigen3::Eigen)
set(fuzz_libs_kitti orchard::mapping_io)
set(fuzz_libs_pcd orchard::mapping_io)
set(fuzz_libs_ouster orchard::mapping_io)
set(fuzz_libs_lcm_log orchard::lcm_log)
set(fuzz_libs_config orchard::common)
set(fuzz_libs_lcm_messages orchard::lcm_adapt orchard::mapping_io orchard::lcm_types)

set(seed_dir ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
set(derived_dir ${CMAKE_CURRENT_BINARY_DIR}/derived)  # seeds made from ../shared/data, not committed
set(fuzz_extra_nmea ${ORCHARD_TEST_DATA_DIR}/nmea)
set(fuzz_extra_config ${PROJECT_SOURCE_DIR}/config)

if(ORCHARD_FUZZ)
  foreach(t IN LISTS fuzz_targets)
    add_executable(fuzz_${t} fuzz_${t}.cpp fuzz_support.cpp ${fuzz_srcs_${t}})
    orchard_target_options(fuzz_${t})
    target_include_directories(fuzz_${t} PRIVATE ${PROJECT_SOURCE_DIR})
    target_link_libraries(fuzz_${t} PRIVATE ${fuzz_libs_${t}})
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
  endforeach()
  add_custom_target(fuzz_all)
  foreach(t IN LISTS fuzz_targets)
    add_dependencies(fuzz_all fuzz_${t})
  endforeach()
elseif(ORCHARD_BUILD_TESTS)
  find_package(Python3 COMPONENTS Interpreter)
  if(Python3_FOUND)
    add_test(NAME fuzz_derived_seeds
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/make_seeds.py
                     --shared ${ORCHARD_TEST_DATA_DIR} --out ${derived_dir})
    set_tests_properties(fuzz_derived_seeds PROPERTIES FIXTURES_SETUP fuzz_seeds TIMEOUT 60)
  endif()
  foreach(t IN LISTS fuzz_targets)
    add_executable(fuzz_${t}_regress fuzz_${t}.cpp fuzz_support.cpp regress_main.cpp ${fuzz_srcs_${t}})
    orchard_target_options(fuzz_${t}_regress)
    target_include_directories(fuzz_${t}_regress PRIVATE ${PROJECT_SOURCE_DIR})
    target_link_libraries(fuzz_${t}_regress PRIVATE ${fuzz_libs_${t}})
    add_test(NAME fuzz_regress_${t}
             COMMAND fuzz_${t}_regress ${seed_dir}/${t} ${derived_dir}/${t} ${fuzz_extra_${t}})
    set_tests_properties(fuzz_regress_${t} PROPERTIES TIMEOUT 120 FIXTURES_REQUIRED fuzz_seeds)
  endforeach()
endif()
