# One library for every solver; each solver's subfolder adds its own sources.
uavcover_library(uavcover_solvers
  SOURCES neighbour_lists.cpp registry.cpp reachability.cpp
  DEPENDS uavcover_models nlohmann_json::nlohmann_json nanoflann::nanoflann Threads::Threads)
foreach(solver nn mmas mip exact_dp mmas_ls)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${solver}/CMakeLists.txt)
    add_subdirectory(${solver})
  endif()
endforeach()
