#pragma once
// Parameters of the exact TOP MIP on CBC.
#include <string>

#include <nlohmann/json.hpp>

namespace uavcover {

struct MipParams {
  bool connectivity_cuts = true;    // x(δ⁻(S)) >= y_i, separated by max-flow at fractional points
  bool incompatibility_cuts = true; // sum of y over a clique of pairwise incompatible targets <= m
  // CBC's general cut generators (probing, Gomory, knapsack, MIR, flow cover). Off by default:
  // on subsampled ch150 they left the root bound where it was and halved the node rate
  // (docs/mip.md).
  bool cbc_cuts = false;
  // The column-generation bound over routes (route_bound.h) before branch-and-cut: its floor joins
  // the model as sum of scores <= bound, and proves the score optimal outright when the start meets it.
  bool route_bound = true;
  double route_bound_share = 0.5;  // most of the time left that column generation may take
  // When the route bound leaves a gap: enumerate the routes a better solution would need and pack
  // them exactly (route_enumeration.h); the same share of the time left.
  bool route_enumeration = true;
  bool distance_phase = true;  // second phase: minimise distance with the optimal score fixed
  bool warm_start = true;      // start from the best of NN and `warm_start_solver`
  // The heuristic whose solution seeds CBC besides NN: "mmas-ls" (default: on subsampled ch150 it
  // supplies the optimum far more often than MMAS, so the proof only has to close the bound),
  // "mmas" (warm_start_iterations iterations) or "nn" (NN only).
  std::string warm_start_solver = "mmas-ls";
  int warm_start_iterations = 100;  // MMAS iterations when warm_start_solver is "mmas" (0: NN only)
  bool log = false;            // CBC's own log on stderr

  nlohmann::json to_json() const;
  // Throws std::invalid_argument naming the parameter.
  void validate() const;
};

}  // namespace uavcover
