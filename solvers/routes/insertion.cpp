#include "solvers/routes/insertion.h"

#include "solvers/flat_index.h"
#include "solvers/routes/plan.h"

namespace uavcover::routes {

Insertion cheapest_insertion(const Instance& instance, const std::vector<NodeIndex>& targets, NodeIndex node) {
  if (targets.empty()) return {0, instance.round_trip(node)};
  Insertion best;
  const int size = static_cast<int>(targets.size());
  NodeIndex before = Instance::start_depot();
  for (int gap = 0; gap <= size; ++gap) {
    const NodeIndex after = gap == size ? instance.end_depot() : targets[static_cast<std::size_t>(gap)];
    const Distance cost = detour(instance, before, node, after);
    if (cost < best.cost) best = {gap, cost};
    before = after;
  }
  return best;
}

namespace {
// Node k of route r once the target at `index` is gone (k = -1: the start depot; k = size - 1: the
// end depot).
NodeIndex reduced_node(const Plan& plan, int r, int index, int k) {
  if (k < 0) return Instance::start_depot();
  if (k >= plan.route_size(r) - 1) return plan.instance().end_depot();
  return plan.route(r)[static_cast<std::size_t>(k < index ? k : k + 1)];
}
}  // namespace

Distance insertion_cost_without(const Plan& plan, int r, int index, int gap, NodeIndex node) {
  if (plan.route_size(r) == 1) return plan.d(Instance::start_depot(), node) + plan.d(node, plan.instance().end_depot());
  return detour(plan.instance(), reduced_node(plan, r, index, gap - 1), node, reduced_node(plan, r, index, gap));
}

Insertion cheapest_insertion_without(const Plan& plan, int r, int index, NodeIndex node) {
  const int size = plan.route_size(r);
  if (size == 1) return {0, insertion_cost_without(plan, r, index, 0, node)};
  // The loop of insertion_cost_without with the route looked up once: this runs for every
  // candidate pair that passes the bound.
  const auto& targets = plan.route(r);
  const auto reduced_at = [&](int k) -> NodeIndex {
    if (k < 0) return Instance::start_depot();
    if (k >= size - 1) return plan.instance().end_depot();
    return targets[static_cast<std::size_t>(k < index ? k : k + 1)];
  };
  Insertion best{0, std::numeric_limits<Distance>::infinity()};
  for (int gap = 0; gap < size; ++gap) {
    const Distance cost = detour(plan.instance(), reduced_at(gap - 1), node, reduced_at(gap));
    if (cost < best.cost) best = {gap, cost};
  }
  return best;
}

const Insertion& InsertionCache::fill(const Plan& plan, int r, NodeIndex node) {
  const int routes = plan.num_routes();
  if (entries_.empty()) entries_.resize(flat_size(plan.instance().num_nodes(), routes));
  Entry& entry = entries_[flat_index(node, r, routes)];
  entry.insertion = cheapest_insertion(plan.instance(), plan.route(r), node);
  entry.stamp = plan.version(r) + 1;
  return entry.insertion;
}

}  // namespace uavcover::routes
