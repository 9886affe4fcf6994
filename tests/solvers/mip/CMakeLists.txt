uavcover_add_test(test_mip
  SOURCES test_mip.cpp
  DEPENDS uavcover_solvers uavcover_validation)
uavcover_add_test(test_route_bound
  SOURCES test_route_bound.cpp
  DEPENDS uavcover_solvers uavcover_validation)
# The "never above optimal" check on subsampled ch150: MIP optimum vs NN and MMAS.
uavcover_add_test(test_mip_ch150
  SOURCES test_mip_ch150.cpp
  DEPENDS uavcover_solvers uavcover_instances uavcover_validation
  LABELS slow)
# The entry check: the MIP's memory estimated before anything is built (issue 14).
uavcover_add_test(test_mip_memory
  SOURCES test_mip_memory.cpp
  DEPENDS uavcover_solvers uavcover_instances
  LABELS solvers)
uavcover_add_test(test_orienteering
  SOURCES test_orienteering.cpp
  DEPENDS uavcover_solvers uavcover_validation)
# The completion bounds route pricing and enumeration prune with.
uavcover_add_test(test_completion_bound
  SOURCES test_completion_bound.cpp
  DEPENDS uavcover_solvers)
# Branch-and-price on the route LP against the exact DP.
uavcover_add_test(test_branch_and_price
  SOURCES test_branch_and_price.cpp
  DEPENDS uavcover_solvers uavcover_validation)
