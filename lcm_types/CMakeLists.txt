# The system's LCM message set (package `orchard`). C++ headers are generated into the build
# tree at build time (never committed) and exposed as orchard::lcm_types; when a JDK and
# /usr/share/java/lcm.jar exist, a jar of the same types lets lcm-spy decode every channel.
set(ORCHARD_LCM_MESSAGES
  chassis_state_t control_request_t controller_status_t drive_cmd_t gnss_fix_t grid_map_t
  mapper_status_t path_t plan_request_t planner_status_t point_cloud_t robot_pose_t tracking_t
  sim_clock_t sim_clock_ack_t path_chunk_t path_request_t signature_t datum_t grid_chunk_t)

set(gen_dir "${CMAKE_CURRENT_BINARY_DIR}/include")
set(lcm_files "")
set(hpp_files "")
set(java_files "")
foreach(msg IN LISTS ORCHARD_LCM_MESSAGES)
  list(APPEND lcm_files "${CMAKE_CURRENT_SOURCE_DIR}/${msg}.lcm")
  list(APPEND hpp_files "${gen_dir}/orchard/${msg}.hpp")
  list(APPEND java_files "${CMAKE_CURRENT_BINARY_DIR}/java/orchard/${msg}.java")
endforeach()

add_custom_command(
  OUTPUT ${hpp_files}
  COMMAND ${CMAKE_COMMAND} -E make_directory "${gen_dir}"
  COMMAND ${LCM_GEN} --cpp --cpp-hpath "${gen_dir}" ${lcm_files}
  DEPENDS ${lcm_files}
  COMMENT "lcm-gen: C++ headers for the orchard message set")
add_custom_target(orchard_lcm_gen DEPENDS ${hpp_files})

add_library(orchard_lcm_types INTERFACE)
add_library(orchard::lcm_types ALIAS orchard_lcm_types)
add_dependencies(orchard_lcm_types orchard_lcm_gen)
target_include_directories(orchard_lcm_types SYSTEM INTERFACE
  "$<BUILD_INTERFACE:${gen_dir}>" "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>")
target_link_libraries(orchard_lcm_types INTERFACE PkgConfig::lcm)
# lcm_coretypes.h reads and writes double/float fields through int64_t*/int32_t* casts; with
# strict aliasing g++ 12 -O2 may drop those accesses (decoded doubles came back as their initial
# value in tools/eval). Every target that encodes or decodes messages therefore gets:
target_compile_options(orchard_lcm_types INTERFACE -fno-strict-aliasing)

set(ORCHARD_LCM_JAR "" CACHE INTERNAL "jar of the orchard LCM types")
set(lcm_system_jar /usr/share/java/lcm.jar)
if(Java_JAVAC_EXECUTABLE AND Java_JAR_EXECUTABLE AND EXISTS ${lcm_system_jar})
  set(jar "${CMAKE_CURRENT_BINARY_DIR}/orchard_lcm_types.jar")
  add_custom_command(
    OUTPUT ${jar}
    COMMAND ${CMAKE_COMMAND} -E rm -rf "${CMAKE_CURRENT_BINARY_DIR}/java" "${CMAKE_CURRENT_BINARY_DIR}/classes"
    COMMAND ${CMAKE_COMMAND} -E make_directory "${CMAKE_CURRENT_BINARY_DIR}/java" "${CMAKE_CURRENT_BINARY_DIR}/classes"
    COMMAND ${LCM_GEN} --java --jpath "${CMAKE_CURRENT_BINARY_DIR}/java" ${lcm_files}
    COMMAND ${Java_JAVAC_EXECUTABLE} -nowarn -cp ${lcm_system_jar} -d "${CMAKE_CURRENT_BINARY_DIR}/classes" ${java_files}
    COMMAND ${Java_JAR_EXECUTABLE} cf ${jar} -C "${CMAKE_CURRENT_BINARY_DIR}/classes" .
    DEPENDS ${lcm_files}
    COMMENT "lcm-gen + javac: orchard_lcm_types.jar for lcm-spy")
  add_custom_target(orchard_lcm_jar ALL DEPENDS ${jar})
  set(ORCHARD_LCM_JAR "${jar}" CACHE INTERNAL "jar of the orchard LCM types")
  install(FILES ${jar} DESTINATION ${CMAKE_INSTALL_DATADIR}/orchard/java)
else()
  message(STATUS "orchard: no JDK or /usr/share/java/lcm.jar; the lcm-spy jar is not built")
endif()

install(FILES ${lcm_files} DESTINATION ${CMAKE_INSTALL_DATADIR}/orchard/lcm_types)

if(ORCHARD_BUILD_TESTS)
  add_subdirectory(tests)
endif()
