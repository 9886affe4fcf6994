#include "solvers/mmas_ls/operators/drop_and_fill.h"

#include <utility>

#include "solvers/mmas_ls/operators/insertion_priority.h"

namespace uavcover::mmas_ls {

std::vector<NodeIndex> DropAndFill::refill(const Plan& plan, const Move& move, Delta& delta) const {
  return refill(plan, move, delta, plan.unrouted());
}

std::vector<NodeIndex> DropAndFill::refill(const Plan& plan, const Move& move, Delta& delta,
                                           const std::vector<NodeIndex>& candidates) const {
  const Instance& instance = plan.instance();
  const int route = move.route;
  const int index = move.index;
  std::vector<NodeIndex> targets = plan.route(route);
  const NodeIndex dropped = targets[static_cast<std::size_t>(index)];
  const Distance reduced_length = plan.length(route) - plan.removal_gain(route, index);
  // Only targets whose insertion bound fits into the freed range can come in.
  std::vector<NodeIndex> pool;
  for (NodeIndex u : candidates) {
    if (instance.score(u) <= 0 || plan.is_routed(u)) continue;
    if (plan.fits(reduced_length + routes::insertion_bound_without(plan, route, index, u))) pool.push_back(u);
  }
  targets.erase(targets.begin() + index);
  pool.push_back(dropped);
  Distance length = routes::path_length(instance, targets);
  Score score_change = -instance.score(dropped);
  while (true) {
    std::size_t best_slot = pool.size();
    int best_gap = -1;
    double best_priority = -1.0;
    for (std::size_t k = 0; k < pool.size(); ++k) {
      const NodeIndex u = pool[k];
      const routes::Insertion insertion = routes::cheapest_insertion(instance, targets, u);
      if (!plan.fits(length + insertion.cost)) continue;
      const double priority = insertion_priority(instance.score(u), insertion.cost);
      if (priority > best_priority) {
        best_priority = priority;
        best_slot = k;
        best_gap = insertion.gap;
      }
    }
    if (best_slot == pool.size()) break;
    const NodeIndex chosen = pool[best_slot];
    targets.insert(targets.begin() + best_gap, chosen);
    length = routes::path_length(instance, targets);
    score_change += instance.score(chosen);
    pool.erase(pool.begin() + static_cast<std::ptrdiff_t>(best_slot));
  }
  if (!plan.fits(length)) {
    // Only on a matrix that breaks the triangle inequality: the drop lengthened the route past the
    // range and nothing refilled it. No move.
    delta = Delta{};
    return plan.route(route);
  }
  delta = Delta{score_change, length - plan.length(route)};
  return targets;
}

std::optional<Delta> DropAndFill::evaluate(const Plan& plan, const Move& move) const {
  if (move.route < 0 || move.route >= plan.num_routes() || move.index < 0 ||
      move.index >= plan.route_size(move.route))
    return std::nullopt;
  Delta delta;
  refill(plan, move, delta);
  return delta;
}

void DropAndFill::apply(Plan& plan, const Move& move) const {
  Delta delta;
  plan.assign(move.route, refill(plan, move, delta));
}

}  // namespace uavcover::mmas_ls
