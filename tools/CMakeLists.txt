# Simulator, vineyard world generator, log replay and tuning, deployment files.
foreach(sub sim vineyard foxglove foxglove_bridge replay eval mission systemd)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt")
    add_subdirectory(${sub})
  endif()
endforeach()
install(PROGRAMS lcm-spy.sh DESTINATION ${CMAKE_INSTALL_BINDIR} RENAME orchard-lcm-spy)
