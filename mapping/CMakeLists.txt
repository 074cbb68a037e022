# core/ (pure algorithms), adapters (io/ or drivers/, rt/), app/ (thin executable).
foreach(sub core grid drivers rt io app)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt")
    add_subdirectory(${sub})
  endif()
endforeach()
