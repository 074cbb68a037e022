# The systemd units are valid (systemd-analyze verify: syntax, ExecStart binaries exist and are
# executable, scheduling settings parse), and the installed tree has what the units need.
find_program(SYSTEMD_ANALYZE systemd-analyze)
if(SYSTEMD_ANALYZE)
  add_test(NAME deploy_systemd_units_verify
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/verify_units.sh ${SYSTEMD_ANALYZE}
                   ${ORCHARD_SYSTEMD_VERIFY_DIR})
  set_tests_properties(deploy_systemd_units_verify PROPERTIES TIMEOUT 60)
  # The units' hardening: systemd-analyze security --offline scores each at 4.0 or better.
  add_test(NAME deploy_systemd_units_security
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/security_score.sh ${SYSTEMD_ANALYZE}
                   ${ORCHARD_SYSTEMD_VERIFY_DIR} 4.0)
  set_tests_properties(deploy_systemd_units_security PROPERTIES TIMEOUT 60 SKIP_RETURN_CODE 77)
endif()
add_test(NAME deploy_cmake_install_tree
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_tree.sh ${PROJECT_BINARY_DIR})
set_tests_properties(deploy_cmake_install_tree PROPERTIES TIMEOUT 300)
