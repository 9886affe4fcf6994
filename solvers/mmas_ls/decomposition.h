#pragma once
// Fixing one route and solving the rest again (docs/mmas-ls.md, "Decomposition"). A local optimum
// of the whole search can be far from the best the other UAVs could do around one of its routes:
// the smaller problem, with one UAV fewer and that route's targets gone, is searched afresh and
// its best is put back beside the fixed route. The searches live in the caller (a nested run of
// the same solver); this file builds the subproblems and splices their answers back.
#include <functional>
#include <optional>
#include <set>
#include <vector>

#include "models/instance.h"
#include "models/solution.h"
#include "solvers/deadline.h"
#include "solvers/routes/plan.h"

namespace uavcover::mmas_ls {

using routes::Plan;

// The instance for every UAV but the one flying route `fixed` of `plan`, over every target that
// route does not visit (served elsewhere or not at all). Target k of `instance` is `parent[k]` of
// the plan's instance.
struct Subproblem {
  Instance instance;
  std::vector<NodeIndex> parent;
};
Subproblem without_route(const Plan& plan, int fixed);

// Solves a subproblem; `index` numbers the subproblems of one call, for the caller's random streams.
using SubproblemSolver = std::function<Solution(const Instance& subproblem, int index)>;

// The routes (as sorted target sets) whose subproblem has been solved: a subproblem is fixed by its
// route alone, so it is not solved twice in one run.
using SolvedRoutes = std::set<std::vector<NodeIndex>>;

// For each non-empty route of `plan` not in `solved`, in order and while `deadline` allows: `solve`
// the problem without it (the route then joins `solved`) and put the route back beside the answer.
// The best such plan (the first of equals), when it is better than `plan`. Every plan it builds is
// checked against the flight range.
std::optional<Plan> resolve_around_each_route(const Plan& plan, const SubproblemSolver& solve,
                                              const Deadline& deadline, SolvedRoutes& solved);

}  // namespace uavcover::mmas_ls
