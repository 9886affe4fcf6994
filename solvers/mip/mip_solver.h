#pragma once
// The exact TOP MIP on CBC (docs/mip.md): a two-index arc model with a distance flow, preprocessed
// with depot distances, strengthened by connectivity and incompatibility cuts, warm-started from
// the best of NN and mmas-ls, and capped by a column-generation bound over routes (route_bound.h),
// which alone proves the score when the warm start meets it. Phase 1 maximises the score; phase 2
// (when phase 1 is proven and time remains) minimises the total distance with the score fixed.
//
// stats.optimal: the score is proven optimal. stats.bound: proven upper bound on the score.
// stats.details: bound, optimal, gap, nodes, cuts {connectivity, incompatibility,
// infeasible_path}, phase {score, distance} each {proven, objective, bound, nodes, time_s,
// stopped, root_lp, root_after_cuts}, root_lp_bound, reachable_targets, arcs, conflict_pairs,
// warm_start, route_bound {...}, route_bound_cap.
#include <memory>

#include "solvers/mip/mip_params.h"
#include "solvers/solver.h"

namespace uavcover {

std::unique_ptr<Solver> make_mip_solver(const MipParams& params);

}  // namespace uavcover
