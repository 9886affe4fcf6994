#include "solvers/mmas_ls/decomposition.h"

#include <algorithm>
#include <string>
#include <utility>

namespace uavcover::mmas_ls {

Subproblem without_route(const Plan& plan, int fixed) {
  const Instance& instance = plan.instance();
  std::vector<NodeIndex> targets;
  for (NodeIndex t = instance.first_target(); t <= instance.last_target(); ++t) {
    if (plan.route_of(t) != fixed) targets.push_back(t);
  }
  Subproblem subproblem{restricted_to_targets(instance, targets, instance.name() + "-without-route")
                            .with_fleet(instance.uavs() - 1, instance.flight_range()),
                        {}};
  subproblem.parent.reserve(targets.size() + 2);
  subproblem.parent.push_back(Instance::start_depot());
  subproblem.parent.insert(subproblem.parent.end(), targets.begin(), targets.end());
  subproblem.parent.push_back(instance.end_depot());
  return subproblem;
}

std::optional<Plan> resolve_around_each_route(const Plan& plan, const SubproblemSolver& solve,
                                              const Deadline& deadline, SolvedRoutes& solved) {
  const Instance& instance = plan.instance();
  if (instance.uavs() < 2) return std::nullopt;
  std::optional<Plan> best;
  int index = 0;
  for (int fixed = 0; fixed < plan.num_routes(); ++fixed) {
    if (plan.route_size(fixed) == 0) continue;
    if (deadline.expired()) break;
    std::vector<NodeIndex> key = plan.route(fixed);
    std::sort(key.begin(), key.end());
    if (!solved.insert(std::move(key)).second) continue;
    const Subproblem subproblem = without_route(plan, fixed);
    const Solution answer = solve(subproblem.instance, index++);
    Solution combined;
    combined.routes.push_back(Route{plan.route(fixed)});
    bool fits = true;
    for (const Route& route : answer.routes) {
      Route mapped;
      for (const NodeIndex node : route.targets) {
        mapped.targets.push_back(subproblem.parent[static_cast<std::size_t>(node)]);
      }
      fits = fits && fits_range(route_length(instance, mapped), instance.flight_range());
      combined.routes.push_back(std::move(mapped));
    }
    if (!fits || static_cast<int>(combined.routes.size()) > instance.uavs()) continue;
    Plan candidate = Plan::from_solution(instance, combined);
    const Plan& incumbent = best ? *best : plan;
    if (is_better(candidate.objective(), incumbent.objective())) best = std::move(candidate);
  }
  return best;
}

}  // namespace uavcover::mmas_ls
