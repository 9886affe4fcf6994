uavcover_library(uavcover_models
  SOURCES distance_rule.cpp instance.cpp solution.cpp
  DEPENDS Eigen3::Eigen)
