#pragma once
// A pool of the distinct routes met in local optima, and their recombination: a small max-coverage
// MIP on CBC picks at most m pool routes that together serve the most score (then the least
// length), which lets good routes found in different solutions meet (in the spirit of the
// set-partitioning recombination of ILS-SP for vehicle routing). Routes picked together may share
// targets; each shared target stays on one of them, and the local search polishes the result.
#include <cstddef>
#include <map>
#include <optional>
#include <vector>

#include "models/instance.h"
#include "solvers/deadline.h"
#include "solvers/routes/plan.h"
#include "solvers/routes/route_model.h"

namespace uavcover::mmas_ls {

using routes::Plan;

// CBC's settings for one recombination with this node limit (no start: recombine adds the
// incumbent's routes).
RouteModel::PackOptions recombination_pack_options(int max_nodes);

class RoutePool {
 public:
  // When more than `capacity` routes are held, the oldest half is forgotten.
  explicit RoutePool(std::size_t capacity);

  // Adds every non-empty route of the plan (for a set of targets, the shortest order seen); each
  // route remembers the best score of a plan it was met in (its rank for recombine's columns).
  void add(const Plan& plan);
  std::size_t size() const { return routes_.size(); }
  // Routes added (new sets or shorter orders) since the last recombine().
  std::size_t added_since_recombination() const { return fresh_; }
  // Route columns CBC was given, summed over all recombinations so far.
  long long columns_offered() const { return columns_offered_; }

  // The best plan of at most m pool routes, with shared targets kept on one route only; nothing
  // when the pool is empty, CBC finds no solution, or a route stops fitting once a shared target is
  // dropped (possible only for matrices that break the triangle inequality). Deterministic: CBC
  // runs on one thread with a node limit; only `deadline` (which also stops it) depends on time.
  // `incumbent` (whose routes must be in the pool) is CBC's first solution. With `max_columns` > 0
  // CBC sees only the incumbent's routes and the best-ranked others up to that many: routes met in
  // the best plans first (the newest first among equals), which bounds each LP's size.
  std::optional<Plan> recombine(const Plan& incumbent, const Deadline& deadline, int max_nodes,
                                std::size_t max_columns = 0);

 private:
  struct PooledRoute {
    std::vector<NodeIndex> targets;  // in flight order
    Distance length = 0.0;
    Score score = 0;
    Score plan_score = 0;   // the best score of a plan this route was met in
    std::size_t added = 0;  // insertion counter, for forgetting the oldest
  };
  void forget_oldest_half();
  // Pool slots CBC sees: the incumbent's (`start`), then the best-ranked others, ascending.
  std::vector<std::size_t> columns_for(const std::vector<std::size_t>& start, std::size_t max_columns) const;

  std::size_t capacity_;
  std::size_t counter_ = 0;
  std::size_t fresh_ = 0;
  long long columns_offered_ = 0;
  std::vector<PooledRoute> routes_;
  std::map<std::vector<NodeIndex>, std::size_t> index_of_;  // sorted targets -> slot in routes_
};

}  // namespace uavcover::mmas_ls
