orchard_add_gtest(orchard_lcm_types_test
  SOURCES roundtrip_test.cpp
  LIBS orchard::lcm_types)
target_include_directories(orchard_lcm_types_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

# A C++ publisher and the Java decoder: proves lcm-spy can decode our channels.
add_executable(orchard_lcm_publish_samples publish_samples.cpp)
orchard_target_options(orchard_lcm_publish_samples)
target_link_libraries(orchard_lcm_publish_samples PRIVATE orchard::lcm_types)
target_include_directories(orchard_lcm_publish_samples PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

if(ORCHARD_LCM_JAR)
  set(check_classes "${CMAKE_CURRENT_BINARY_DIR}/decode_check")
  add_custom_command(
    OUTPUT "${check_classes}/orchard_tools/DecodeCheck.class"
    COMMAND ${CMAKE_COMMAND} -E make_directory "${check_classes}"
    COMMAND ${Java_JAVAC_EXECUTABLE} -nowarn -cp "/usr/share/java/lcm.jar:${ORCHARD_LCM_JAR}"
            -d "${check_classes}" "${PROJECT_SOURCE_DIR}/lcm_types/java/DecodeCheck.java"
    DEPENDS "${PROJECT_SOURCE_DIR}/lcm_types/java/DecodeCheck.java" orchard_lcm_jar
    COMMENT "javac DecodeCheck")
  add_custom_target(orchard_lcm_decode_check ALL
                    DEPENDS "${check_classes}/orchard_tools/DecodeCheck.class")
  set(ORCHARD_JAVA_CLASSPATH "/usr/share/java/lcm.jar:${ORCHARD_LCM_JAR}:${check_classes}"
      CACHE INTERNAL "classpath for the Java decode check")
  add_test(NAME lcm_java_decodes_cpp_messages
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/java_decode_test.sh
            $<TARGET_FILE:orchard_lcm_publish_samples> "${ORCHARD_JAVA_CLASSPATH}")
  set_tests_properties(lcm_java_decodes_cpp_messages PROPERTIES TIMEOUT 60)
endif()
