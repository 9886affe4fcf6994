# The route core every route-based solver shares (docs/architecture.md, "solvers/routes/").
uavcover_library(uavcover_routes
  SOURCES
    insertion.cpp
    plan.cpp
  DEPENDS uavcover_models)
