# Cross-process tests (LCM between processes, log replay, end to end). Unit tests live beside
# their code.
foreach(sub support controller sim replay mission deploy fuzz mapping foxglove hostile)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt")
    add_subdirectory(${sub})
  endif()
endforeach()
