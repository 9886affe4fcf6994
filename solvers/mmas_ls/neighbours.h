#pragma once
// Facts about an instance that several operators and the driver look up: each node's nearest
// targets, and whether the distance matrix is symmetric.
#include <vector>

#include "models/instance.h"

namespace uavcover::mmas_ls {

// Nearest targets of each node (by distance, ties by index), shared by the moves that use
// neighbourhoods. Exact (`count` each) by a full sort up to kLargeInstanceTargets targets; above it
// the k-d tree's certain prefixes (solvers/neighbour_lists.h): the exact list's first entries, up to
// `count` of them, O(n log n) in all.
using NearestTargetLists = std::vector<std::vector<NodeIndex>>;
NearestTargetLists nearest_targets(const Instance& instance, int count);
// True when d(i, j) == d(j, i) for all nodes: reversing a segment then keeps its inner length.
// Plane rules (Euclidean, ATT) are symmetric by construction; other instances are checked on the
// dense matrix.
bool symmetric_distances(const Instance& instance);

}  // namespace uavcover::mmas_ls
