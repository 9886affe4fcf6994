# The route core first: every solver may build on it.
add_subdirectory(routes)
# One library for every solver; each solver's subfolder adds its own sources.
uavcover_library(uavcover_solvers
  SOURCES neighbour_lists.cpp registry.cpp reachability.cpp parameters.cpp
  DEPENDS uavcover_models uavcover_routes nlohmann_json::nlohmann_json nanoflann::nanoflann Threads::Threads)
foreach(solver nn mmas mip exact_dp mmas_ls)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${solver}/CMakeLists.txt)
    add_subdirectory(${solver})
  endif()
endforeach()
