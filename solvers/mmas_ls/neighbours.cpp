#include "solvers/mmas_ls/neighbours.h"

#include <algorithm>

#include "solvers/mmas_ls/large_instance.h"
#include "solvers/neighbour_lists.h"

namespace uavcover::mmas_ls {

namespace {
// Every node's `count` nearest targets by a sort of all targets: O(n² log n), exact on any matrix.
NearestTargetLists exact_nearest_targets(const Instance& instance, int count) {
  NearestTargetLists lists(static_cast<std::size_t>(instance.num_nodes()));
  std::vector<NodeIndex> targets;
  for (NodeIndex t = instance.first_target(); t <= instance.last_target(); ++t) targets.push_back(t);
  std::vector<std::pair<Distance, NodeIndex>> scratch;
  for (NodeIndex node = 0; node < instance.num_nodes(); ++node) {
    nearest_among(instance, node, targets, count, scratch, lists[static_cast<std::size_t>(node)]);
  }
  return lists;
}
}  // namespace

NearestTargetLists nearest_targets(const Instance& instance, int count) {
  if (!is_large_instance(instance)) return exact_nearest_targets(instance, count);
  // The k-d tree's certain prefixes: the exact lists' first entries, sometimes fewer of them.
  const uavcover::NeighbourLists tree_lists(instance, count);
  NearestTargetLists lists(static_cast<std::size_t>(instance.num_nodes()));
  for (NodeIndex node = 0; node < instance.num_nodes(); ++node) {
    const auto list = tree_lists.of(node);
    lists[static_cast<std::size_t>(node)].assign(list.begin(), list.end());
  }
  return lists;
}

bool symmetric_distances(const Instance& instance) {
  // The plane rules are symmetric by construction (hypot and the squares ignore the sign of dx, dy,
  // and the roundings and the depot rule do not look at the order); large instances have no matrix.
  if (!instance.explicit_distances() && instance.distance_rule().metric != CoordinateMetric::geo) return true;
  const DistanceMatrix matrix = instance.dense_distances();
  return matrix == matrix.transpose();
}

}  // namespace uavcover::mmas_ls
