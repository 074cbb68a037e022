# orchard-planner: core/ (algorithms), io/ (files), app/ (CLI and LCM service), bench/
# (side-by-side benchmarks).
foreach(sub core io app bench)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt")
    add_subdirectory(${sub})
  endif()
endforeach()
