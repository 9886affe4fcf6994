#pragma once
// The exact TOP MIP on CBC (docs/mip.md): a two-index arc model with a distance flow, preprocessed
// with depot distances, strengthened by connectivity and incompatibility cuts, warm-started from
// the best of NN and a heuristic, and capped by a column-generation bound over routes
// (route_bound.h), which alone proves the score when the warm start meets it. The solve is a
// pipeline of named stages over one proof state (warm start, score column generation, the fleet
// edge bound (m >= 2, symmetric closed tours: fleet_edge_bound.h), score enumeration, score
// branch-and-price on the route LP, score branch-and-cut, then distance column generation,
// distance enumeration and distance branch-and-cut), each returning a report; phase 2 (the
// distance stages, when the score is proven and time remains) minimises the total distance with
// the score fixed.
//
// stats.optimal: the score is proven optimal. stats.bound: proven upper bound on the score.
// stats.details, every key it can hold (docs/mip.md, "Details"):
//   step_times_s {preprocessing, warm_start_and_route_bound, lp_build, score_phase, distance_phase},
//   stopped_in (only when the deadline stopped preprocessing), reachable_targets, arcs,
//   conflict_pairs, warm_start {source, score, distance}, route_bound {...},
//   route_bound_below_start, fleet_edge_bound {method, bound, plain, passes, rows, budget_cuts,
//   time_s, cap_before},
//   fleet_edge_bound_below_start, route_enumeration {...}, branch_and_price {...}, route_bound_cap,
//   distance_route_bound {...},
//   distance_bound_enumeration {...}, route_bound_distance_phase {...}, distance_enumeration {...},
//   bound, optimal, gap, nodes, cuts {connectivity, incompatibility, infeasible_path},
//   separation_calls, rejected_incumbents, root_lp_bound, phase {score, distance} (each ran,
//   proven, stopped, objective, bound, nodes, time_s, root_lp, root_after_cuts; distance also
//   skipped_for_time, method), repaired, and with the orienteering model (one UAV, orienteering.h)
//   orienteering {edges, root_bound, root_passes, root_rows, root_time_s} and cuts.logical.
#include <functional>
#include <memory>
#include <string>

#include "solvers/mip/mip_params.h"
#include "solvers/solver.h"

namespace uavcover {

// The heuristic whose solution seeds the MIP besides NN (MipParams::warm_start_solver). The MIP
// gives it a context of its own: a seed derived from the run's, a quarter of the time left and the
// run's threads. An empty `solve` means NN only.
struct WarmStartHeuristic {
  std::string name;  // details.warm_start.source when its solution is the better one
  std::function<Solution(const Instance&, SolveContext&)> solve;
};

// The registry passes the heuristic the parameters name (solvers/registry.h, mip_warm_start).
std::unique_ptr<Solver> make_mip_solver(const MipParams& params, WarmStartHeuristic heuristic);

}  // namespace uavcover
