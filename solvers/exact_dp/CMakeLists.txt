target_sources(uavcover_solvers PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/exact_dp_solver.cpp)
