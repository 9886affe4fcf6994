#pragma once
// Parameters of the state-of-the-art solver: MAX-MIN Ant System with local search, plus iterated
// local search chains (ruin and recreate) around good solutions (see docs/mmas-ls.md).
#include <nlohmann/json.hpp>

namespace uavcover {

struct MmasLsParams {
  int ants = 3;                 // ants per iteration, each followed by local search
  int perturbations = 8;        // ILS chains, one ruin-and-recreate step each per iteration
  long long iterations = 0;     // cap on iterations; 0 = none
  int stall_iterations = 0;     // stop after this many iterations without improvement; 0 = auto
  int restart_after = 0;        // reset pheromone after this many without improvement; 0 = auto
  double rho = 0.2;             // evaporation rate
  double alpha = 1.0;           // pheromone exponent
  double beta = 2.0;            // heuristic exponent
  double score_exponent = 1.0;  // gamma in eta_ij = score_j^gamma / d_ij
  double p_best = 0.05;         // MMAS tau_min: chance of rebuilding the best once converged
  int candidates = 20;          // candidate list size per node for the ants
  int neighbours = 12;          // nearest targets the inter-route moves try
  double ruin_fraction = 0.3;   // at most this share of the served targets is removed per ruin
  double acceptance = 0.03;     // a chain accepts solutions down to (1 - acceptance) x best score
  // Route-pool recombination (a max-coverage MIP over the routes of past local optima) after every
  // `pool_interval` iterations without improvement; 0 = off.
  int pool_interval = 50;
  int pool_capacity = 3000;     // routes kept in the pool (the oldest half is dropped beyond)
  int pool_nodes = 200;         // CBC node limit per recombination

  nlohmann::json to_json() const;
  // Throws std::invalid_argument with a message naming the parameter.
  void validate() const;
};

}  // namespace uavcover
