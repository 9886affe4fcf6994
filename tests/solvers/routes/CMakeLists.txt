uavcover_add_test(test_route_model
  SOURCES test_route_model.cpp
  DEPENDS uavcover_routes
  LABELS solvers)
uavcover_add_test(test_routes
  SOURCES test_insertion_cache.cpp
  DEPENDS uavcover_routes
  LABELS solvers routes)
