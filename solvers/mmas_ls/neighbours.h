#pragma once
// Facts about an instance that several operators and the driver look up: each node's nearest
// targets, and whether the distance matrix is symmetric.
#include <vector>

#include "models/instance.h"

namespace uavcover::mmas_ls {

// Nearest targets of each node (by distance, ties by index), shared by the moves that use
// neighbourhoods.
using NeighbourLists = std::vector<std::vector<NodeIndex>>;
NeighbourLists nearest_targets(const Instance& instance, int count);
// True when d(i, j) == d(j, i) for all nodes: reversing a segment then keeps its inner length.
bool symmetric_distances(const Instance& instance);

}  // namespace uavcover::mmas_ls
