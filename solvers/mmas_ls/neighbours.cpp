#include "solvers/mmas_ls/neighbours.h"

#include <algorithm>

namespace uavcover::mmas_ls {

NeighbourLists nearest_targets(const Instance& instance, int count) {
  NeighbourLists lists(static_cast<std::size_t>(instance.num_nodes()));
  std::vector<NodeIndex> targets;
  for (NodeIndex t = instance.first_target(); t <= instance.last_target(); ++t) targets.push_back(t);
  for (NodeIndex node = 0; node < instance.num_nodes(); ++node) {
    std::vector<NodeIndex> others;
    for (NodeIndex t : targets) {
      if (t != node) others.push_back(t);
    }
    const auto keep = std::min<std::size_t>(static_cast<std::size_t>(std::max(count, 0)), others.size());
    std::partial_sort(others.begin(), others.begin() + static_cast<std::ptrdiff_t>(keep), others.end(),
                      [&](NodeIndex a, NodeIndex b) {
                        const Distance da = instance.distance(node, a);
                        const Distance db = instance.distance(node, b);
                        return da != db ? da < db : a < b;
                      });
    others.resize(keep);
    lists[static_cast<std::size_t>(node)] = std::move(others);
  }
  return lists;
}

bool symmetric_distances(const Instance& instance) {
  const DistanceMatrix matrix = instance.dense_distances();
  return matrix == matrix.transpose();
}

}  // namespace uavcover::mmas_ls
