#pragma once
// Where mmas-ls switches to its large-instance path (docs/mmas-ls.md, "Large instances"). Above
// kLargeInstanceTargets targets on an instance with a spatial index (NeighbourLists::applies), every
// part that used to look at all n targets per node, per route or per step looks at candidates
// instead: neighbour lists from the k-d tree, pheromone only on each node's candidate arcs, the score
// moves and the recreate step only on unrouted targets near a route, and no route pool. Below it
// (ch150, the Chao sets, every golden case) nothing changes.
#include "models/instance.h"
#include "solvers/neighbour_lists.h"
#include "solvers/nn/nn_solver.h"

namespace uavcover::mmas_ls {

// The same size as NN's switch to neighbour lists: below it the full scans cost less than building
// the lists, and the exact lists and dense tables (24 n² bytes) stay small (96 MB at 2 000 targets).
inline constexpr int kLargeInstanceTargets = kNnListTargets;

inline bool is_large_instance(const Instance& instance) {
  return instance.num_targets() > kLargeInstanceTargets && uavcover::NeighbourLists::applies(instance);
}

}  // namespace uavcover::mmas_ls
