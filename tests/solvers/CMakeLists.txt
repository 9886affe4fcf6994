# One test program per solver, in its own subfolder (routes/: the route core they share); registry/ tests every solver through the registry.
foreach(solver nn mmas mip exact_dp mmas_ls routes registry)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${solver}/CMakeLists.txt)
    add_subdirectory(${solver})
  endif()
endforeach()
