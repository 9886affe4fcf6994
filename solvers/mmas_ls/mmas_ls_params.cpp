#include "solvers/mmas_ls/mmas_ls_params.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace uavcover {

nlohmann::json MmasLsParams::to_json() const {
  return {{"ants", ants},
          {"perturbations", perturbations},
          {"iterations", iterations},
          {"stall_iterations", stall_iterations},
          {"restart_after", restart_after},
          {"rho", rho},
          {"alpha", alpha},
          {"beta", beta},
          {"score_exponent", score_exponent},
          {"p_best", p_best},
          {"candidates", candidates},
          {"neighbours", neighbours},
          {"ruin_fraction", ruin_fraction},
          {"acceptance", acceptance},
          {"pool_interval", pool_interval},
          {"pool_capacity", pool_capacity},
          {"pool_nodes", pool_nodes}};
}

namespace {
void require(bool ok, const std::string& message) {
  if (!ok) throw std::invalid_argument("mmas-ls: " + message);
}
bool finite(double value) { return std::isfinite(value); }
}  // namespace

void MmasLsParams::validate() const {
  require(ants >= 0, "ants must be >= 0, got " + std::to_string(ants));
  require(perturbations >= 0, "perturbations must be >= 0, got " + std::to_string(perturbations));
  require(ants + perturbations >= 1, "ants + perturbations must be at least 1");
  require(iterations >= 0, "iterations must be >= 0 (0 = no cap), got " + std::to_string(iterations));
  require(stall_iterations >= 0,
          "stall_iterations must be >= 0 (0 = auto), got " + std::to_string(stall_iterations));
  require(restart_after >= 0, "restart_after must be >= 0 (0 = auto), got " + std::to_string(restart_after));
  require(finite(rho) && rho > 0.0 && rho <= 1.0, "rho must be in (0, 1], got " + std::to_string(rho));
  require(finite(alpha) && alpha >= 0.0, "alpha must be >= 0, got " + std::to_string(alpha));
  require(finite(beta) && beta >= 0.0, "beta must be >= 0, got " + std::to_string(beta));
  require(finite(score_exponent) && score_exponent >= 0.0,
          "score_exponent must be >= 0, got " + std::to_string(score_exponent));
  require(finite(p_best) && p_best > 0.0 && p_best < 1.0,
          "p_best must be in (0, 1), got " + std::to_string(p_best));
  require(candidates >= 1, "candidates must be >= 1, got " + std::to_string(candidates));
  require(neighbours >= 1, "neighbours must be >= 1, got " + std::to_string(neighbours));
  require(finite(ruin_fraction) && ruin_fraction > 0.0 && ruin_fraction <= 1.0,
          "ruin_fraction must be in (0, 1], got " + std::to_string(ruin_fraction));
  require(finite(acceptance) && acceptance >= 0.0 && acceptance < 1.0,
          "acceptance must be in [0, 1), got " + std::to_string(acceptance));
  require(pool_interval >= 0, "pool_interval must be >= 0 (0 = off), got " + std::to_string(pool_interval));
  require(pool_capacity >= 2, "pool_capacity must be >= 2, got " + std::to_string(pool_capacity));
  require(pool_nodes >= 1, "pool_nodes must be >= 1, got " + std::to_string(pool_nodes));
}

}  // namespace uavcover
