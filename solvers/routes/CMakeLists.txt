# The route core shared by the solvers: Plan and its insertion cache, the set-packing model over
# route columns and the CBC run it is solved with (docs/architecture.md, "solvers/routes/").
uavcover_library(uavcover_routes
  SOURCES
    cbc_run.cpp
    insertion.cpp
    plan.cpp
    route_model.cpp
  DEPENDS uavcover_models PkgConfig::COIN)
