#pragma once
// Parameters of the exact TOP MIP on CBC.
#include <string>

#include <nlohmann/json.hpp>

#include "solvers/parameters.h"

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
  // Weight of the best-bound duals where column generation prices exactly (Wentges smoothing;
  // 0: the master's duals). docs/mip.md measures it.
  double dual_smoothing = 0.5;
  // Subset-row cuts over target triples the root's route LP may add once it is optimal (0: none;
  // at most kMaxSubsetRowCuts, the width of a label's cut memory). docs/mip.md measures them.
  static constexpr int kMaxSubsetRowCuts = 128;
  int subset_row_cuts = kMaxSubsetRowCuts;
  // Each cut remembers a route's visits only within the targets the LP solution it cut off needs
  // (limited memory, route_bound.h). Off by default: weaker cuts, and on Chao set 4 no faster
  // (docs/mip.md).
  bool limited_memory_cuts = false;
  // When the route bound leaves a gap: enumerate the routes a better solution would need and pack
  // them exactly (route_enumeration.h); the same share of the time left.
  bool route_enumeration = true;
  // Partial paths route enumeration may grow before it gives up: 24 + 8·⌈targets/64⌉ bytes each,
  // about 170 MB at the default on 150 targets (docs/mip.md). At most kMaxEnumerationLabels, which
  // keeps them (and their vector's growth) well inside a solver's 4 GiB of working memory.
  int enumeration_labels = 3'000'000;
  static constexpr int kMaxEnumerationLabels = 20'000'000;
  // When a gap is still left: branch-and-price on the route LP (route_bound.h), branching on
  // targets; the same share of the time left.
  bool branch_and_price = true;
  // One UAV on a symmetric closed tour: solve both phases on the orienteering edge model
  // (orienteering.h) instead of the route stages and the arc model.
  bool orienteering_model = true;
  // m >= 2 UAVs on a symmetric closed tour: the scaled one-route edge LP (fleet_edge_bound.h) caps
  // the score after column generation. Off by default: valid and fast (2-4 s on full ch150), but
  // never tighter there than the arc model's plain LP, which now bounds every run (docs/mip.md).
  bool fleet_edge_bound = false;
  bool distance_phase = true;  // second phase: minimise distance with the optimal score fixed
  bool warm_start = true;      // start from the best of NN and `warm_start_solver`
  // The heuristic whose solution seeds CBC besides NN: "mmas-ls" (default: on subsampled ch150 it
  // supplies the optimum far more often than MMAS, so the proof only has to close the bound),
  // "mmas" (warm_start_iterations iterations) or "nn" (NN only).
  std::string warm_start_solver = "mmas-ls";
  int warm_start_iterations = 100;  // MMAS iterations when warm_start_solver is "mmas" (0: NN only)
  bool log = false;            // CBC's own log on stderr

  // The heuristics warm_start_solver may name.
  static constexpr const char* kWarmStartSolvers[] = {"mmas-ls", "mmas", "nn"};

  static constexpr param::SetInfo kParameterSet{"mip", "mip", param::Naming::key};
  static auto parameters() {
    using P = MipParams;
    return std::tuple{
        param::declare("connectivity_cuts", &P::connectivity_cuts)
            .with_flag("--no-connectivity-cuts")
            .with_help("no connectivity cuts"),
        param::declare("incompatibility_cuts", &P::incompatibility_cuts)
            .with_flag("--no-incompatibility-cuts")
            .with_help("no incompatibility cuts"),
        param::declare("distance_phase", &P::distance_phase)
            .with_flag("--no-distance-phase")
            .with_help("skip minimising distance at the optimal score"),
        param::declare("warm_start", &P::warm_start).with_flag("--no-warm-start").with_help("no heuristic start"),
        param::declare("route_bound", &P::route_bound)
            .with_flag("--no-route-bound")
            .with_help("no column-generation route bound before branch-and-cut"),
        param::declare("route_bound_share", &P::route_bound_share)
            .with_flag("--route-bound-share")
            .with_help("most of the time left the route bound may take")
            .above(0.0)
            .at_most(1.0),
        param::declare("dual_smoothing", &P::dual_smoothing)
            .with_flag("--dual-smoothing")
            .with_help("weight of the best-bound duals in column generation's exact pricing (0: none)")
            .at_least(0.0)
            .below(1.0),
        param::declare("subset_row_cuts", &P::subset_row_cuts)
            .with_flag("--subset-row-cuts")
            .with_help("subset-row cuts the root's route LP may add once column generation converges")
            .at_least(0)
            .at_most(kMaxSubsetRowCuts)
            .zero_meaning("none"),
        param::declare("limited_memory_cuts", &P::limited_memory_cuts)
            .with_flag("--limited-memory-cuts")
            .with_help("subset-row cuts remember visits only where the LP solution they cut off needs it"),
        param::declare("route_enumeration", &P::route_enumeration)
            .with_flag("--no-route-enumeration")
            .with_help("no route enumeration when the route bound leaves a gap"),
        param::declare("enumeration_labels", &P::enumeration_labels)
            .with_flag("--enumeration-labels")
            .with_help("partial paths route enumeration may grow before it gives up")
            .at_least(1)
            .at_most(kMaxEnumerationLabels),
        param::declare("branch_and_price", &P::branch_and_price)
            .with_flag("--no-branch-and-price")
            .with_help("no branch-and-price on the route LP when enumeration leaves a gap"),
        param::declare("orienteering_model", &P::orienteering_model)
            .with_flag("--no-orienteering-model")
            .with_help("no orienteering edge model for one UAV (route stages and arc model instead)"),
        param::declare("fleet_edge_bound", &P::fleet_edge_bound)
            .with_flag("--fleet-edge-bound")
            .with_help("also the scaled one-route edge LP bound (m >= 2, symmetric closed tours)"),
        param::declare("cbc_cuts", &P::cbc_cuts).with_flag("--cbc-cuts").with_help("also run CBC's own cut generators"),
        param::declare("warm_start_solver", &P::warm_start_solver)
            .with_flag("--warm-start-solver")
            .with_help("heuristic seeding CBC besides NN")
            .one_of(kWarmStartSolvers),
        param::declare("warm_start_iterations", &P::warm_start_iterations)
            .with_flag("--warm-start-iterations")
            .with_help("MMAS iterations of a mmas warm start")
            .at_least(0)
            .zero_meaning("NN only"),
        param::declare("log", &P::log).with_flag("--mip-log").with_help("show CBC's log on stderr"),
    };
  }

  nlohmann::json to_json() const;
  // Throws std::invalid_argument naming the parameter.
  void validate() const;
};

}  // namespace uavcover
