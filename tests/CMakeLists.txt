# One GoogleTest program per concern, each registered through uavcover_add_test.
foreach(concern models instances validation solvers reports experiments cli scripts golden)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${concern}/CMakeLists.txt)
    add_subdirectory(${concern})
  endif()
endforeach()
