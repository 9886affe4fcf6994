# The route core shared by the solvers: the set-packing model over route columns and the CBC run
# it is solved with (docs/architecture.md, "solvers/routes/").
uavcover_library(uavcover_routes
  SOURCES route_model.cpp cbc_run.cpp
  DEPENDS uavcover_models PkgConfig::COIN)
