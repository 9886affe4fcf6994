#pragma once
// Closing the last gap with routes (docs/mip.md, "Route enumeration"). Take the route bound's dual
// point (π, μ), with bound D = Σ π + m·μ and every route's reduced profit p(r) − π(r) − μ <= 0. A
// solution scoring at least T is at most m disjoint routes, and
//     T <= Σ_r p(r) = Σ_r (p(r) − π(r) − μ) + Σ_r (π(r) + μ) <= Σ_r (reduced profit of r) + D,
// so each of its routes has reduced profit >= T − D. When D − T is small those routes are few:
// enumerate every elementary one (the shortest per target set), and solve the set packing over
// them exactly (CBC). A packing optimum below T proves that no solution reaches T.
#include <cstdint>
#include <limits>
#include <vector>

#include <nlohmann/json.hpp>

#include "models/types.h"
#include "solvers/deadline.h"
#include "solvers/mip/route_bound.h"
#include "solvers/mip/top_formulation.h"

namespace uavcover::mip {

// What the packing optimises: the most score (are there solutions scoring `target`?), or the
// least total distance among solutions scoring at least `target` (phase 2, with `target` the
// proven optimum: the routes of every such solution are above the same threshold).
enum class PackingGoal { most_score, least_distance };

struct EnumerationOptions {
  long long label_limit = 3'000'000;  // partial paths; beyond it the enumeration gives up
  long long route_limit = 200'000;    // target sets closed into routes; beyond it, gives up
  // least_distance: a packing at most this long is known (the incumbent); CBC prunes against it.
  Distance known_distance = std::numeric_limits<Distance>::infinity();
  long long packing_nodes = -1;  // CBC nodes the packing may take (-1: no limit)
};

// The most reachable targets route enumeration handles: a target set is a bit mask of at most
// four 64-bit words (ch150's 149 targets take three).
inline constexpr int kMaxEnumerationTargets = 256;

// An enumerated route: the shortest per target set (local target t is bit (t − 1) mod 64 of word
// (t − 1) / 64; as many words as the instance's targets need).
struct EnumeratedRoute {
  std::vector<std::uint64_t> targets;
  Distance length = 0.0;
  std::vector<int> route;  // local numbering, depots excluded
};

struct RouteEnumeration {
  bool complete = false;        // every such route is listed
  const char* stopped_by = "";  // why not: "targets", "labels", "routes", "time"
  std::vector<EnumeratedRoute> routes;
  long long labels = 0;         // partial paths grown from both depots
};

// Every elementary route whose reduced profit under `prices` is at least `threshold`. Needs at most
// kMaxEnumerationTargets targets.
RouteEnumeration enumerate_routes(const TopFormulation& formulation, const RoutePrices& prices, double threshold,
                                  const EnumerationOptions& options, const Deadline& deadline);

struct RoutePacking {
  // Every route at or above the threshold was enumerated and the packing solved to optimality:
  // `best_score` is then the best score among solutions scoring at least `target` (most_score: 0
  // when there is none; least_distance: below it when there is none).
  bool complete = false;
  Score target = 0;
  Score best_score = 0;
  Distance total_distance = 0.0;
  bool found = false;  // a packing scoring at least `target` exists (least_distance: the one given)
  std::vector<std::vector<int>> routes;  // the best packing, local numbering, elementary
  double threshold = 0.0;                // T − D
  long long labels = 0;
  long long routes_enumerated = 0;
  long long nodes = 0;  // CBC nodes of the packing
  // most_score, the packing stopped between nodes: no packing of the enumerated routes, so no
  // solution scoring at least `target`, scores more than this (+infinity: unknown).
  double score_bound = std::numeric_limits<double>::infinity();
  const char* stopped_by = "";  // why it is not complete: "", "targets", "labels", "routes", "time", "nodes"
  double time_s = 0.0;

  nlohmann::json to_json() const;
};

// The packing over every route whose reduced profit under `prices` is at least `threshold`.
RoutePacking pack_enumerated_routes(const TopFormulation& formulation, const RoutePrices& prices, double threshold,
                                    Score target, PackingGoal goal, const EnumerationOptions& options,
                                    const Deadline& deadline);

// The thresholds, lowered so that LP noise never drops a route that belongs to a better solution.
// From a score bound D: the routes of a solution scoring at least `target` (T − D, above).
double score_threshold(const ScoreBound& score_bound, Score target);
// From a distance bound L (compute_distance_bound): the routes of a solution flying at most
// `distance_limit` (with every route's reduced profit ≤ 0, each is ≥ −(distance_limit − L)).
double distance_threshold(const DistanceBound& distance_bound, Distance distance_limit);

// With a score bound's dual point and score_threshold: needs a finite `bound` and
// `dual_point_bound` (with its duals) and at most kMaxEnumerationTargets targets.
RoutePacking pack_enumerated_routes(const TopFormulation& formulation, const ScoreBound& bound,
                                    Score target, PackingGoal goal, const EnumerationOptions& options,
                                    const Deadline& deadline);

}  // namespace uavcover::mip
