#include "solvers/mmas_ls/mmas_ls_params.h"

#include <stdexcept>

namespace uavcover {

nlohmann::json MmasLsParams::to_json() const { return param::to_json(*this); }

void MmasLsParams::validate() const {
  param::validate_fields(*this);
  if (ants + perturbations < 1) {
    throw std::invalid_argument("mmas-ls ants + perturbations (--ants, --perturbations) must be at least 1");
  }
}

}  // namespace uavcover
