uavcover_add_test(test_solver_registry
  SOURCES test_fleet_cap.cpp test_against_exact_dp.cpp test_reachability.cpp
  DEPENDS uavcover_solvers uavcover_instances uavcover_validation
  TIMEOUT 200
  LABELS solvers)
