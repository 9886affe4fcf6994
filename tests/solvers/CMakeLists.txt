# One test program per solver, in its own subfolder; registry/ tests every solver through the registry.
foreach(solver routes nn mmas mip exact_dp mmas_ls registry)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${solver}/CMakeLists.txt)
    add_subdirectory(${solver})
  endif()
endforeach()
