uavcover_add_test(test_route_model
  SOURCES test_route_model.cpp
  DEPENDS uavcover_routes
  LABELS solvers)
