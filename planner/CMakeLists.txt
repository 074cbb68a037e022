# orchard-planner: core/ (algorithms), io/ (files), app/ (CLI and LCM service), testing/
# (synthetic grids for tests and benchmarks), bench/ (side-by-side benchmarks).
foreach(sub core testing io app bench)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt")
    add_subdirectory(${sub})
  endif()
endforeach()
