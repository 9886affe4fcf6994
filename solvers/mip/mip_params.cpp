#include "solvers/mip/mip_params.h"

#include <stdexcept>
#include <string>

namespace uavcover {

nlohmann::json MipParams::to_json() const {
  return {{"connectivity_cuts", connectivity_cuts},
          {"incompatibility_cuts", incompatibility_cuts},
          {"cbc_cuts", cbc_cuts},
          {"route_bound", route_bound},
          {"route_bound_share", route_bound_share},
          {"route_enumeration", route_enumeration},
          {"distance_phase", distance_phase},
          {"warm_start", warm_start},
          {"warm_start_solver", warm_start_solver},
          {"warm_start_iterations", warm_start_iterations},
          {"log", log}};
}

void MipParams::validate() const {
  if (warm_start_solver != "nn" && warm_start_solver != "mmas" && warm_start_solver != "mmas-ls") {
    throw std::invalid_argument("mip warm_start_solver must be nn, mmas or mmas-ls, got '" +
                                warm_start_solver + "'");
  }
  if (!(route_bound_share > 0.0 && route_bound_share <= 1.0)) {
    throw std::invalid_argument("mip route_bound_share must be in (0, 1], got " + std::to_string(route_bound_share));
  }
  if (warm_start_iterations < 0) {
    throw std::invalid_argument("mip warm_start_iterations must be >= 0, got " +
                                std::to_string(warm_start_iterations));
  }
}

}  // namespace uavcover
