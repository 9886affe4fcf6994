target_sources(uavcover_solvers PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/mmas_ls_params.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/plan.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/operators.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/local_search.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/colony.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/route_pool.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/mmas_ls_solver.cpp)
