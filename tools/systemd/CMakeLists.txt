# systemd units for the three services and the target grouping them.
#   cmake --install puts the units in <prefix>/lib/systemd/system and the default configs in
#   ORCHARD_SYSCONFDIR (default /etc/orchard), never overwriting an operator's edited file
#   (a changed default lands beside it as <name>.yaml.dist).
set(ORCHARD_SYSCONFDIR "/etc/orchard" CACHE PATH "where the services read their YAML")
set(ORCHARD_SYSTEMD_UNITDIR "${CMAKE_INSTALL_PREFIX}/lib/systemd/system"
    CACHE PATH "where the systemd units are installed")
set(ORCHARD_DOCDIR "${CMAKE_INSTALL_FULL_DATADIR}/doc/orchard")
set(ORCHARD_CONFDIR "${ORCHARD_SYSCONFDIR}")

set(units orchard-controller orchard-mapper orchard-planner)
if(TARGET orchard-foxglove-bridge)
  list(APPEND units orchard-foxglove-bridge)
endif()
foreach(unit IN LISTS units)
  # Installed units point at the installed binaries.
  set(CONTROLLER_EXE "${CMAKE_INSTALL_FULL_BINDIR}/orchard-controller")
  set(MAPPER_EXE "${CMAKE_INSTALL_FULL_BINDIR}/orchard-mapper")
  set(PLANNER_EXE "${CMAKE_INSTALL_FULL_BINDIR}/orchard-planner")
  set(BRIDGE_EXE "${CMAKE_INSTALL_FULL_BINDIR}/orchard-foxglove-bridge")
  configure_file(${unit}.service.in ${CMAKE_CURRENT_BINARY_DIR}/install/${unit}.service @ONLY)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/install/${unit}.service
          DESTINATION ${ORCHARD_SYSTEMD_UNITDIR})
  # Build-tree copies point at the build-tree binaries, so `systemd-analyze verify` can check
  # the ExecStart lines before anything is installed.
  set(CONTROLLER_EXE "$<TARGET_FILE:orchard-controller>")
  set(MAPPER_EXE "$<TARGET_FILE:orchard-mapper>")
  set(PLANNER_EXE "$<TARGET_FILE:orchard-planner>")
  set(BRIDGE_EXE "$<TARGET_FILE:orchard-foxglove-bridge>")
  set(ORCHARD_CONFDIR "${PROJECT_SOURCE_DIR}/config")
  configure_file(${unit}.service.in ${CMAKE_CURRENT_BINARY_DIR}/stage/${unit}.service.gen @ONLY)
  file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/verify/${unit}.service
       INPUT ${CMAKE_CURRENT_BINARY_DIR}/stage/${unit}.service.gen)
  set(ORCHARD_CONFDIR "${ORCHARD_SYSCONFDIR}")
endforeach()
configure_file(orchard.target ${CMAKE_CURRENT_BINARY_DIR}/verify/orchard.target COPYONLY)
install(FILES orchard.target DESTINATION ${ORCHARD_SYSTEMD_UNITDIR})

install(FILES ${PROJECT_SOURCE_DIR}/docs/operations.md ${PROJECT_SOURCE_DIR}/docs/architecture.md
        DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/orchard OPTIONAL)
install(CODE "
  foreach(name robot site controller mapper planner sim vineyard replay foxglove_bridge)
    set(src \"${PROJECT_SOURCE_DIR}/config/\${name}.yaml\")
    set(dst \"\$ENV{DESTDIR}${ORCHARD_SYSCONFDIR}/\${name}.yaml\")
    if(EXISTS \"\${src}\")
      if(EXISTS \"\${dst}\")
        file(READ \"\${src}\" a)
        file(READ \"\${dst}\" b)
        if(NOT a STREQUAL b)
          message(STATUS \"Keeping edited \${dst}; new default in \${dst}.dist\")
          configure_file(\"\${src}\" \"\${dst}.dist\" COPYONLY)
        endif()
      else()
        message(STATUS \"Installing: \${dst}\")
        configure_file(\"\${src}\" \"\${dst}\" COPYONLY)
      endif()
    endif()
  endforeach()
")

set(ORCHARD_SYSTEMD_VERIFY_DIR "${CMAKE_CURRENT_BINARY_DIR}/verify" CACHE INTERNAL "")
