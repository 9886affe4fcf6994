#pragma once
// An elite set of diverse good solutions and path relinking between them (in the spirit of
// Souffriau et al. 2010's path relinking for the TOP, here route-based): a walk from one elite
// plan towards another imposes the guide's routes one at a time, repairs each intermediate plan
// with cheapest insertion and local search, and keeps the best plan met on the way.
#include <cstddef>
#include <optional>
#include <vector>

#include "solvers/mmas_ls/local_search.h"
#include "solvers/routes/plan.h"

namespace uavcover::mmas_ls {

using routes::Plan;

// Share of the two plans' legs (undirected, the two depots counted as one node) that only one of them flies: 0 for
// the same routes in any order or direction, 1 for plans without a common leg.
double plan_distance(const Plan& a, const Plan& b);

// Up to `capacity` plans, best objective first, pairwise at least `min_distance` apart
// (plan_distance). A candidate too close to a member replaces it only when better; otherwise it
// enters when better than the worst member of a full set. Deterministic: no randomness, ties keep
// the member already held.
class EliteSet {
 public:
  EliteSet(std::size_t capacity, double min_distance);
  // True when the candidate entered the set.
  bool offer(const Plan& candidate);
  const std::vector<Plan>& plans() const { return plans_; }
  std::size_t size() const { return plans_.size(); }

 private:
  std::size_t capacity_;
  double min_distance_;
  std::vector<Plan> plans_;
};

// The walk from `from` to `guide`: while a route of the guide is not flown by the current plan,
// every such route is tried in turn (its targets taken off their routes, the route put in place of
// the plan's route sharing most targets with it among those not yet imposed, displaced targets
// re-inserted greedily) and the best trial is kept; each kept step is polished by `search` on a
// copy. Returns the best polished intermediate plan (the guide itself excluded), or nothing when
// the plans differ by at most one route. Deterministic.
std::optional<Plan> relink(const Plan& from, const Plan& guide, const LocalSearch& search);

}  // namespace uavcover::mmas_ls
