#pragma once
// A route-based upper bound on the score (docs/mip.md, "Route bound"): the LP relaxation of the
// set-packing model over routes,
//     max Σ_r p(r) λ_r   s.t.   Σ_r a_ir λ_r <= 1 (every target),   Σ_r λ_r <= m,   λ >= 0,
// solved by column generation. Each column is one route that fits the range on its own, which the
// arc model's LP cannot see (it spends m·FR as one budget), so this bound is much tighter.
//
// The pricing problem (the route of largest reduced profit) is solved exactly over ng-routes
// (Baldacci, Mingozzi, Roberti 2011): a route may revisit a target only after leaving its
// neighbourhood, so the LP may use a few non-elementary routes and the bound stays valid (it
// relaxes the route set). Exact rounds label from both depots up to half the range and join the
// halves. When the LP optimum uses a non-elementary route, the neighbourhoods on its cycle grow
// and the LP is solved again (decremental state-space relaxation).
//
// Whenever a pricing round finishes, the duals give a valid bound Σ π_i + m (μ + max(0, rc*)),
// so a run stopped by the deadline or the label limit still returns the best bound it proved.
//
// Once the score bound's LP is optimal over elementary routes, subset-row cuts on target triples
// S (Jepsen, Petersen, Spoorendonk and Pisinger 2008),  Σ_r ⌊|r ∩ S| / 2⌋ λ_r <= 1,  valid for any
// packing of routes, cut off its fractional solution; pricing then charges a route the cut's dual
// σ_S at every second visit to S (labels remember the parity per cut), the bound gains + Σ σ_S, and
// column generation goes on. By default each cut's memory is limited (SubsetRow). Cuts are
// separated at the root only; branch-and-price keeps them.
// The master is a RouteModel (solvers/routes/); what differs between the score bound and the
// distance bound (objective, score row, bound direction, stop test) is one policy per bound.
#include <array>
#include <functional>
#include <limits>
#include <vector>

#include <nlohmann/json.hpp>

#include "solvers/deadline.h"
#include "solvers/mip/top_formulation.h"

namespace uavcover::mip {

// A subset-row cut Σ_r α(r) λ_r <= 1 over a triple of local targets. With memory M, a route's
// coefficient α(r) sums ⌊visits of the triple / 2⌋ over the stretches of r within M (a target
// outside M ends a stretch); M holds the triple, and with M = every target α(r) = ⌊|r ∩ S| / 2⌋.
// Any α(r) <= ⌊|r ∩ S| / 2⌋ keeps the cut valid for every packing of routes.
struct SubsetRow {
  std::array<int, 3> triple{};
  std::vector<int> memory;  // sorted local targets
};
// α(r) of the cut for a route (local targets in visiting order).
int subset_row_coefficient(const SubsetRow& cut, const std::vector<int>& route);

struct RouteBoundOptions {
  int initial_neighbourhood = 8;   // ng-set size: the target and its nearest targets
  int max_neighbourhood = 32;      // growth cap of the ng-sets (bit width of the label memory)
  long long label_limit = 4'000'000;  // labels per pricing round; beyond it the round is abandoned
  int columns_per_round = 40;      // best routes added to the master per pricing round
  // Exact pricing labels from both depots up to half the range and joins the halves (else
  // forward over the whole range).
  bool bidirectional = true;
  // Labels kept per node in the heuristic pricing tried before each exact round (0: exact only).
  int heuristic_labels_per_node = 8;
  // Stop as soon as the bound is below this: the caller needs no more (e.g. it proves its incumbent).
  double stop_below = -std::numeric_limits<double>::infinity();
  // The distance bound's counterpart: stop as soon as the lower bound is at least this.
  double stop_above = std::numeric_limits<double>::infinity();
  // Score bound only: stop as soon as the master's LP over elementary routes reaches this. No
  // more pricing can then take the bound below it (branch-and-price branches there instead).
  double stop_at_lp = std::numeric_limits<double>::infinity();
  // Weight α of the best-bound duals in the point exact pricing is run at (Wentges smoothing;
  // 0: the master's duals only). In [0, 1).
  double dual_smoothing = 0.5;
  // Score bound only: subset-row cuts over target triples the root may add in all (0: none; at most
  // kMaxSubsetRowCuts, the width of a label's cut memory), and per separation round.
  int subset_row_cuts = 128;
  int cuts_per_round = 12;
  static constexpr int kMaxSubsetRowCuts = 128;
  // True: each cut remembers a route's visits to its triple only within the targets the LP solution
  // it cut off passes between them (limited memory, Pecin, Pessoa, Poggi and Uchoa 2017): it still
  // cuts that solution off, and pricing's labels forget its parity elsewhere, which keeps their
  // dominance strong, but the cut is weaker. False: every target remembers (Jepsen et al.); on
  // Chao set 4 that bound more in the same time (docs/mip.md).
  bool limited_memory_cuts = false;
  // Score bound only: called after every exact pricing round with the rounds so far and the best
  // bound so far (a run's progress; may be empty).
  std::function<void(int rounds, double bound)> on_round;
  // Score bound only: cuts the master holds from the start, before any it separates (they count
  // towards subset_row_cuts; a triple of distinct local targets, a sorted memory holding it).
  std::vector<SubsetRow> start_cuts;
};


// A dual point priced on routes: the reduced profit of route r is
//     Σ_{i∈r} profit_i − length_weight · length(r) − fleet,
// and it is at most 0 for every route (the dual point is feasible).
struct RoutePrices {
  std::vector<double> profit;  // per local node, 0 at the depots
  double fleet = 0.0;
  double length_weight = 0.0;
};

// What one column generation did, whichever bound it computed.
struct ColumnGeneration {
  bool converged = false;     // the master LP is optimal over all ng-routes
  bool elementary = false;    // ... and its solution uses elementary routes only
  bool reached_stop = false;  // stopped early: the bound met the options' stop value
  bool reached_lp = false;    // stopped early: an elementary LP solution met options.stop_at_lp
  double lp_value = 0.0;      // last master LP value
  int rounds = 0;             // exact pricing rounds
  int heuristic_rounds = 0;
  int smoothed_rounds = 0;    // exact rounds priced at a smoothed dual point (of `rounds`)
  int columns = 0;            // columns in the master
  int neighbourhood_growths = 0;
  long long labels = 0;       // labels created over all rounds
  bool stopped = false;       // cut short by the deadline or the label limit
  double time_s = 0.0;
  // The dual point that gives the bound: π per local node (0 at the depots), μ already raised by
  // the best reduced profit, and σ, the weight of the score in pricing (1 for the score bound).
  // Empty while the bound is infinite. Route enumeration starts from it. With subset-row cuts the
  // point keeps no cut duals: each cut's σ_S is folded into π by halves over S, which keeps every
  // route's reduced profit at most 0, and `dual_point_bound` is what the point proves on its own
  // (`bound` itself without cuts; looser with them, when the best point is one priced with cuts).
  std::vector<double> target_duals;
  double fleet_dual = 0.0;
  double score_dual = 0.0;
  double dual_point_bound = std::numeric_limits<double>::quiet_NaN();
  // Where branching goes on from: the master's routes and the ng-sets N(v) per local node as the
  // run left them (v first, then the targets in the order they joined).
  std::vector<std::vector<int>> master_routes;
  std::vector<std::vector<int>> neighbourhoods;
};

// The score bound (compute_score_bound): every route r has p(r) − π(r) − μ <= 0 and
// bound = Σ π + m·μ is an upper bound on the score of any solution.
struct ScoreBound : ColumnGeneration {
  double bound = std::numeric_limits<double>::infinity();  // +infinity until a pricing round finished
  // Subset-row cuts: those in the master, the separation rounds that added them and the bound
  // before the first (+infinity: none separated).
  std::vector<SubsetRow> subset_rows;
  int cut_rounds = 0;
  double bound_before_cuts = std::numeric_limits<double>::infinity();

  // The reduced profits of routes under the dual point in `target_duals` (its bound is
  // `dual_point_bound`; needs a finite one).
  RoutePrices prices(const TopFormulation& formulation) const;
  nlohmann::json to_json() const;
};

// The distance bound (compute_distance_bound): Σ_{i∈r} (σ p_i − π_i) − length(r) − μ <= 0 for every
// route, and bound = σ·min_score − Σ π − m·μ is a lower bound on the distance of any solution
// scoring at least min_score.
struct DistanceBound : ColumnGeneration {
  double bound = -std::numeric_limits<double>::infinity();  // −infinity until a pricing round finished

  RoutePrices prices(const TopFormulation& formulation) const;
  nlohmann::json to_json() const;
};

// Routes are given in the formulation's local numbering (targets 1..K, depots excluded); they seed
// the master and need not be disjoint. Stops early once the bound is below options.stop_below.
ScoreBound compute_score_bound(const TopFormulation& formulation, const std::vector<std::vector<int>>& start_routes,
                               const RouteBoundOptions& options, const Deadline& deadline);

// Phase 2's counterpart (docs/mip.md, "Distance bound"): a lower bound on the total distance of any
// solution scoring at least `min_score`, from the LP
//     min Σ_r d(r) λ_r   s.t.   Σ_r a_ir λ_r <= 1,   Σ_r λ_r <= m,   Σ_r p(r) λ_r >= min_score,
// by the same column generation (pricing maximises Σ (σ p_i − π_i) − d(r) − μ). The start routes
// must score at least `min_score` together, so that the first master is feasible. Stops early once
// the bound is at least options.stop_above.
DistanceBound compute_distance_bound(const TopFormulation& formulation,
                                     const std::vector<std::vector<int>>& start_routes, Score min_score,
                                     const RouteBoundOptions& options, const Deadline& deadline);

// Branch-and-price on the score bound (docs/mip.md, "Branch-and-price"): when the route LP at the
// root still allows a better score than the incumbent's, branch on the target the LP covers most
// fractionally, "on no route" against "on some route" (Boussier, Feillet and Gendreau 2007), and
// price each node's LP with the same ng-route column generation, the root's columns and ng-sets
// carried over. "On some route" makes the target's row an equality; a fleet slack at a cost above
// any score keeps the LP feasible, so a node the fleet cannot serve prices out below the
// threshold. A node is pruned when its bound is below the next score step; an LP solution that
// packs elementary routes is a solution, and raises the step. Nodes are taken best bound first.
struct ScoreBranching {
  Score incumbent = 0;     // the best score known: the start's, or the best solution met
  bool proven = false;     // every node was pruned: no solution scores more than `incumbent`
  double bound = std::numeric_limits<double>::infinity();  // no solution scores more
  int nodes = 0;           // nodes whose column generation ran
  int open = 0;            // nodes left when it stopped
  int unresolved = 0;      // nodes it could not branch on or price exactly (their bound stays)
  int max_depth = 0;
  int target_branches = 0;  // nodes branched on a target ...
  int arc_branches = 0;     // ... and on an arc between targets (the targets' cover was integral)
  int early_branches = 0;   // nodes branched before pricing converged: their elementary LP reached the step
  int columns = 0;         // columns in the master at the end
  long long labels = 0;
  bool stopped = false;    // the deadline or the node limit came first
  double time_s = 0.0;
  // The best solution met in the tree, scoring more than the start (local numbering; empty: none).
  std::vector<std::vector<int>> solution;
  nlohmann::json to_json() const;
};

struct BranchingOptions {
  Score step = 1;                   // scores differ by multiples of this
  double relative_margin = 0.0;     // a node is pruned below (incumbent + step)·(1 − margin)
  long long node_limit = 1'000'000;
  // Called before each node with the nodes priced so far, the tree's bound and the incumbent (the
  // tree's progress; may be empty).
  std::function<void(int nodes, double bound, Score incumbent)> on_node;
};

// Needs `root` from compute_score_bound (its routes and ng-sets); `incumbent` is the start's score.
ScoreBranching branch_on_targets(const TopFormulation& formulation, const ScoreBound& root, Score incumbent,
                                 const BranchingOptions& branching, const RouteBoundOptions& options,
                                 const Deadline& deadline);

}  // namespace uavcover::mip
