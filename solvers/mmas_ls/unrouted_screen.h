#pragma once
// Which unrouted targets the score moves and the recreate step try on each route. On small
// instances every unrouted target, on every route, as the search has always done. On large ones
// (large_instance.h) only the unrouted targets in the neighbour lists of the route's targets and of
// the depots: a target far from every node of a route has a long insertion, and trying all n of them
// on every route at every move is what made the search quadratic (replace and ejection-insert took
// over half of a run on 3 000 targets). An empty route still tries every unrouted target (each at
// the O(1) cost of its round trip).
#include <vector>

#include "solvers/mmas_ls/neighbours.h"
#include "solvers/routes/plan.h"

namespace uavcover::mmas_ls {

class UnroutedScreen {
 public:
  // `neighbours` null: no screen (every unrouted target on every route). Both must outlive it; the
  // screen follows the plan's edits (per-route version stamps).
  UnroutedScreen(const routes::Plan& plan, const NearestTargetLists* neighbours);

  // The unrouted targets to try on route r. With a screen it is cached while route r is unchanged,
  // so it may list targets routed since by another route's edit: callers skip routed targets.
  const std::vector<NodeIndex>& for_route(int r);
  // Whether target u is tried on route r (u unrouted).
  bool tries(int r, NodeIndex u);
  // The unrouted targets some route tries: without a screen the plan's unrouted list (in its
  // order), with one their union in index order.
  std::vector<NodeIndex> on_some_route();
  // Where u goes into route r and at what extra length: without a screen the exact cheapest gap
  // (the plan's cache, O(route size) after the route changed); with one the cheapest of the gaps
  // next to u's nearest targets on route r and at the two depots, O(list size): refilling the cache
  // for every candidate of a route of 1 000 targets after each insertion took seconds per insertion
  // sweep on 100 000 targets. Ties: the lower gap.
  routes::Insertion insertion(int r, NodeIndex u) const;

 private:
  const routes::Plan* plan_;
  const NearestTargetLists* neighbours_;
  std::vector<unsigned long long> stamps_;       // per route: version + 1 when near_ was built; 0: never
  std::vector<std::vector<NodeIndex>> near_;     // per route, in index order
};

}  // namespace uavcover::mmas_ls
