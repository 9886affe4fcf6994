#pragma once
// One route read into arrays for the local search's innermost loops.
#include <vector>

#include "models/instance.h"
#include "solvers/routes/plan.h"

namespace uavcover::mmas_ls {

// Route r with both depots (path[g] and path[g + 1] are the ends of gap g, the leg a move at cut g
// breaks) and each gap's length (leg[g]): the sweeps read a gap's ends and length from these
// instead of the depot tests of node_before / node_at_or_end and a distance lookup. Reloaded after
// every applied move.
struct RouteArrays {
  std::vector<NodeIndex> path;
  std::vector<Distance> leg;

  void load(const routes::Plan& plan, int r) {
    const auto& targets = plan.route(r);
    path.assign(1, Instance::start_depot());
    path.insert(path.end(), targets.begin(), targets.end());
    path.push_back(plan.instance().end_depot());
    leg.resize(path.size() - 1);
    for (std::size_t g = 0; g + 1 < path.size(); ++g) leg[g] = plan.d(path[g], path[g + 1]);
  }
};

}  // namespace uavcover::mmas_ls
