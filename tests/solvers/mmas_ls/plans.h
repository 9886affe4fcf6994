#pragma once
// Plans for the mmas-ls tests: built from target lists, and checked by the independent validator.
#include <vector>

#include "solvers/routes/plan.h"
#include "validation/validator.h"

namespace uavcover::testing {

inline bool valid(const routes::Plan& plan) {
  ClaimedSolution claimed;
  for (int r = 0; r < plan.num_routes(); ++r) claimed.routes.push_back(plan.route(r));
  return validate_solution(plan.instance(), claimed).ok();
}

inline routes::Plan plan_of(const Instance& instance, const std::vector<std::vector<NodeIndex>>& routes) {
  Solution solution;
  for (const auto& targets : routes) solution.routes.push_back(Route{targets});
  return routes::Plan::from_solution(instance, solution);
}

}  // namespace uavcover::testing
