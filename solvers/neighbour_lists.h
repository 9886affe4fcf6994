#pragma once
// Each node's nearest targets, from a k-d tree on the coordinates (nanoflann), so that a solver on
// a large instance looks at a few candidates per step instead of all n targets.
//
// A list is cut to the prefix that is certain: every target it leaves out is farther (or as far
// and of higher index). Scanning a list in order therefore finds the same target as a scan over all
// targets would, whenever the list contains an acceptable one; a solver falls back to the full scan
// only when it does not. Results do not depend on whether lists are used.
//
// nearest_among is the exact scan for the distance rules without such an index (GEO, explicit
// matrices) and for small instances.
#include <span>
#include <utility>
#include <vector>

#include "models/instance.h"
#include "models/types.h"

namespace uavcover {

class NeighbourLists {
 public:
  // True for coordinate instances whose distance grows with the plane distance (Euclidean and ATT
  // rules, rounded or not). GEO and explicit matrices have no such index.
  static bool applies(const Instance& instance);

  // Up to `per_node` nearest targets of every node (depots included as query points). Requires
  // applies(instance).
  NeighbourLists(const Instance& instance, int per_node);

  // The certain prefix of `node`'s nearest targets, ordered by (distance, node index); never
  // contains `node` itself.
  std::span<const NodeIndex> of(NodeIndex node) const {
    const auto at = static_cast<std::size_t>(node);
    return {targets_.data() + begin_[at], targets_.data() + begin_[at + 1]};
  }
  // Bytes held, for the benchmark.
  std::size_t bytes() const { return targets_.size() * sizeof(NodeIndex) + begin_.size() * sizeof(std::size_t); }

 private:
  std::vector<NodeIndex> targets_;   // every node's list, back to back
  std::vector<std::size_t> begin_;  // node v's list is targets_[begin_[v], begin_[v + 1])
};

// The (at most) `count` members of `candidates` nearest to `node`, ordered by (distance, node index),
// `node` itself left out, written to `nearest` (cleared first). A partial sort over |candidates|
// distances: exact on any distance rule. `scratch` is reused between calls.
void nearest_among(const Instance& instance, NodeIndex node, std::span<const NodeIndex> candidates, int count,
                   std::vector<std::pair<Distance, NodeIndex>>& scratch, std::vector<NodeIndex>& nearest);

}  // namespace uavcover
