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

// The most targets one ruin removes on a large instance. A share of the served targets (30 % by
// default) is 3 000 targets at 100 000, a recreate and local search of seconds per chain step that is
// rarely accepted; small ruins (as in slack-induced string removals) make many cheap steps. Not tuned.
inline constexpr int kLargeRuinTargets = 50;

inline bool is_large_instance(const Instance& instance) {
  return instance.num_targets() > kLargeInstanceTargets && uavcover::NeighbourLists::applies(instance);
}

}  // namespace uavcover::mmas_ls
