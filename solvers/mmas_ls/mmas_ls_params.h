#pragma once
// Parameters of the state-of-the-art solver: MAX-MIN Ant System with local search, plus iterated
// local search chains (ruin and recreate) around good solutions (see docs/mmas-ls.md).
#include <nlohmann/json.hpp>

#include "solvers/parameters.h"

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
  int pool_nodes = 50;          // CBC node limit per recombination
  int pool_columns = 1500;      // routes CBC sees per recombination, best-ranked first; 0 = the whole pool
  double pool_backoff = 1.0;    // each fruitless recombination multiplies the wait before the next
  // Path relinking between the best plan and an elite set of diverse good plans, at the same
  // stalls as the recombination; 0 = off.
  int elite_size = 6;
  double elite_distance = 0.1;  // least plan_distance between two elite plans
  // Once the best has stalled for decomposition_share of the stall limit: for each route, a nested
  // run on the problem without it; beyond decomposition_uavs + 1 UAVs, on the problem of it and its
  // nearest routes, the others fixed (docs/mmas-ls.md, "Decomposition").
  bool decomposition = true;
  double decomposition_share = 0.5;
  int decomposition_stall = 0;  // stall limit of each nested run; 0 = automatic
  int decomposition_uavs = 3;   // routes a nested run flies afresh (besides idle UAVs); the rest are fixed

  static constexpr param::SetInfo kParameterSet{"mmas-ls", "mmas-ls (docs/mmas-ls.md)", param::Naming::key};
  static auto parameters() {
    using P = MmasLsParams;
    return std::tuple{
        // The colony's flags are shared with mmas (each solver keeps its own default); a shared flag
        // shows the help of its first declaration, so the helps match.
        param::declare("ants", &P::ants).with_flag("--ants").with_help("ants per iteration").at_least(0),
        param::declare("iterations", &P::iterations)
            .with_flag("--iterations")
            .with_help("iterations")
            .at_least(0)
            .zero_meaning("no cap"),
        param::declare("rho", &P::rho).with_flag("--rho").with_help("evaporation rate").above(0.0).at_most(1.0),
        param::declare("alpha", &P::alpha).with_flag("--alpha").with_help("pheromone exponent").at_least(0.0),
        param::declare("beta", &P::beta).with_flag("--beta").with_help("heuristic exponent").at_least(0.0),
        param::declare("perturbations", &P::perturbations)
            .with_flag("--perturbations")
            .with_help("ruin-and-recreate steps per iteration")
            .at_least(0),
        param::declare("stall_iterations", &P::stall_iterations)
            .with_flag("--stall-iterations")
            .with_help("stop after this many iterations without improvement")
            .at_least(0)
            .zero_meaning("automatic"),
        param::declare("restart_after", &P::restart_after)
            .with_flag("--restart-after")
            .with_help("reset the trails after this many iterations without improvement")
            .at_least(0)
            .zero_meaning("automatic"),
        param::declare("score_exponent", &P::score_exponent)
            .with_flag("--score-exponent")
            .with_help("gamma in eta = score^gamma / d")
            .at_least(0.0),
        param::declare("p_best", &P::p_best)
            .with_flag("--p-best")
            .with_help("MMAS p_best, fixes tau_min")
            .above(0.0)
            .below(1.0),
        param::declare("candidates", &P::candidates)
            .with_flag("--candidates")
            .with_help("candidate list size")
            .at_least(1),
        param::declare("neighbours", &P::neighbours)
            .with_flag("--neighbours")
            .with_help("neighbours tried by inter-route moves")
            .at_least(1),
        param::declare("ruin_fraction", &P::ruin_fraction)
            .with_flag("--ruin-fraction")
            .with_help("largest share of targets removed per ruin")
            .above(0.0)
            .at_most(1.0),
        param::declare("acceptance", &P::acceptance)
            .with_flag("--acceptance")
            .with_help("accepted score loss of a search chain")
            .at_least(0.0)
            .below(1.0),
        param::declare("pool_interval", &P::pool_interval)
            .with_flag("--pool-interval")
            .with_help("recombine the route pool after this many iterations without improvement")
            .at_least(0)
            .zero_meaning("off"),
        param::declare("pool_capacity", &P::pool_capacity)
            .with_flag("--pool-capacity")
            .with_help("routes kept in the pool")
            .at_least(2),
        param::declare("pool_nodes", &P::pool_nodes)
            .with_flag("--pool-nodes")
            .with_help("CBC node limit per recombination")
            .at_least(1),
        param::declare("pool_columns", &P::pool_columns)
            .with_flag("--pool-columns")
            .with_help("routes CBC sees per recombination, those of the best plans first")
            .at_least(0)
            .zero_meaning("the whole pool"),
        param::declare("pool_backoff", &P::pool_backoff)
            .with_flag("--pool-backoff")
            .with_help("factor on the wait before the next recombination after one that gains nothing")
            .at_least(1.0),
        param::declare("elite_size", &P::elite_size)
            .with_flag("--elite-size")
            .with_help("plans in the elite set that path relinking walks between")
            .at_least(0)
            .zero_meaning("no path relinking"),
        param::declare("elite_distance", &P::elite_distance)
            .with_flag("--elite-distance")
            .with_help("least share of legs two elite plans must differ in")
            .at_least(0.0)
            .at_most(1.0),
        param::declare("decomposition", &P::decomposition)
            .with_flag("--no-decomposition")
            .with_help("no nested runs around each route of the best plan when the search stalls"),
        param::declare("decomposition_share", &P::decomposition_share)
            .with_flag("--decomposition-share")
            .with_help("share of the stall limit the best waits for before the decomposition")
            .above(0.0)
            .at_most(1.0),
        param::declare("decomposition_stall", &P::decomposition_stall)
            .with_flag("--decomposition-stall")
            .with_help("iterations without improvement that end each nested run of the decomposition")
            .at_least(0)
            .zero_meaning("automatic"),
        param::declare("decomposition_uavs", &P::decomposition_uavs)
            .with_flag("--decomposition-uavs")
            .with_help("routes of the best plan each nested decomposition run flies afresh; the others stay")
            .at_least(1),
    };
  }

  nlohmann::json to_json() const;
  // Throws std::invalid_argument with a message naming the parameter.
  void validate() const;
};

}  // namespace uavcover
