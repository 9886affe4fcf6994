target_sources(uavcover_solvers PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/arc_phase.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/fleet_edge_bound.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/mip_memory.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/mip_params.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/mip_solver.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/orienteering.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/route_bound.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/route_enumeration.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/top_cuts.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/top_formulation.cpp)
