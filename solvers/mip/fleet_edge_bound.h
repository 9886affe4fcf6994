#pragma once
// A score bound for m >= 2 UAVs on a symmetric closed tour from the orienteering edge model of ONE
// route (orienteering.h), docs/mip.md ("The fleet edge bound"). Let Q be the LP of that model with
// its globally valid cuts (subtour, logical, conflict cliques, infeasible routes): every feasible
// route, and the empty route, is a point of Q.
//
// Lagrangian form (the lead of issue #17): for any target duals π >= 0, every route r has
// Σ_{i∈r} (p_i − π_i) <= UB(π) := max { Σ (p_i − π_i) y_i : (x, y) ∈ Q }, so
//     score <= Σ π_i + m · max(0, UB(π))            (the route LP's dual with μ = max(0, UB)).
// By LP duality the best of these over all π is
//     min_π Σ π_i + m · max_{Q} (p − π)·y  =  m · max { p·y : (x, y) ∈ Q, y_i <= 1/m },
// one LP (the "scaled" edge LP): a solution's routes r_1..r_k (k <= m, disjoint) give the point
// (1/m) Σ χ(r_k) of Q, with y <= 1/m, worth score/m. The scaled LP is computed directly (with the
// cut loop run at its own points), and the Lagrangian form at duals when given. Scaled by m, the
// LP is the aggregated two-index model of m routes, so it is never tighter than the arc model's LP
// (full ch150: 115.4 against 109-115 for m = 3); the pipeline runs it only on request
// (MipParams::fleet_edge_bound).
#include <limits>
#include <vector>

#include <nlohmann/json.hpp>

#include "models/instance.h"
#include "solvers/deadline.h"
#include "solvers/mip/top_formulation.h"

namespace uavcover::mip {

struct FleetEdgeBound {
  // m · (scaled LP value): +infinity when the LP was not solved to optimality once.
  double bound = std::numeric_limits<double>::infinity();
  double plain = std::numeric_limits<double>::infinity();  // the scaled LP before any cut, times m
  int passes = 0;
  int rows = 0;
  long long budget_cuts = 0;  // route budget cuts among the rows (both loops)
  double time_s = 0.0;
  // Σ π + m · max(0, UB(π)) at the duals handed in (+infinity when none or not solved), with the
  // cut loop's passes at those prizes.
  double lagrangian = std::numeric_limits<double>::infinity();
  double lagrangian_route_bound = std::numeric_limits<double>::quiet_NaN();  // UB(π)
  int lagrangian_passes = 0;
  double lagrangian_time_s = 0.0;
  nlohmann::json to_json() const;
};

// `duals`: π per local node (0 at the depots; empty: no Lagrangian evaluation). The scaled LP
// runs first; its rows stay for the Lagrangian LP (every row is valid for every route).
FleetEdgeBound compute_fleet_edge_bound(const TopFormulation& f, const Instance& instance,
                                        const std::vector<double>& duals, const Deadline& deadline);

// The Lagrangian upper bound alone on the best single-route profit for arbitrary prizes per local
// node (index 1..K; may be negative): max Σ prize_i y_i over Q after the cut loop (+infinity when
// the LP was not solved). For tests.
double route_profit_upper_bound(const TopFormulation& f, const Instance& instance, const std::vector<double>& prize,
                                const Deadline& deadline);

}  // namespace uavcover::mip
