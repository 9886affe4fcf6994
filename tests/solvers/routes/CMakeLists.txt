uavcover_add_test(test_routes
  SOURCES test_insertion_cache.cpp
  DEPENDS uavcover_routes
  LABELS solvers routes)
