// Decomposition: the problem without one route keeps every other target, its distances and one UAV
// fewer; an answer to it goes back beside the fixed route only when the whole plan gets better and
// fits the range; a route is solved around once; and the solver that decomposes is the same for one
// and two threads.
#include <gtest/gtest.h>

#include <vector>

#include "models/random.h"
#include "solvers/mmas_ls/decomposition.h"
#include "solvers/mmas_ls/mmas_ls_solver.h"
#include "tests/solvers/mmas_ls/plans.h"
#include "tests/solvers/mmas_ls/random_instances.h"

namespace uavcover::mmas_ls {
namespace {

using uavcover::testing::plan_of;
using uavcover::testing::random_instance;
using uavcover::testing::solve_mmas_ls;
using uavcover::testing::three_clusters;
using uavcover::testing::valid;

// The subproblem's targets with these source ids (the test instances number sources like nodes).
std::vector<NodeIndex> sub_targets(const Instance& subproblem, const std::vector<SourceId>& ids) {
  std::vector<NodeIndex> targets;
  for (const SourceId id : ids) targets.push_back(*subproblem.target_with_source_id(id));
  return targets;
}

TEST(Decomposition, TheProblemWithoutARouteKeepsEveryOtherTargetAndItsDistances) {
  Rng rng(31);
  const Instance instance = random_instance(rng, 14, 3, 0.7, false);
  const Plan plan = plan_of(instance, {{1, 2, 3}, {4, 5}, {}});
  const Subproblem subproblem = without_route(plan, 0);
  EXPECT_EQ(subproblem.instance.uavs(), 2);
  EXPECT_EQ(subproblem.instance.flight_range(), instance.flight_range());
  ASSERT_EQ(subproblem.instance.num_targets(), 11);
  ASSERT_EQ(subproblem.parent.size(), static_cast<std::size_t>(subproblem.instance.num_nodes()));
  EXPECT_EQ(subproblem.parent.front(), Instance::start_depot());
  EXPECT_EQ(subproblem.parent.back(), instance.end_depot());
  for (NodeIndex a = 0; a < subproblem.instance.num_nodes(); ++a) {
    const NodeIndex pa = subproblem.parent[static_cast<std::size_t>(a)];
    EXPECT_NE(plan.route_of(pa), 0) << "a target of the fixed route is in the subproblem";
    EXPECT_EQ(subproblem.instance.score(a), instance.score(pa));
    for (NodeIndex b = 0; b < subproblem.instance.num_nodes(); ++b) {
      const NodeIndex pb = subproblem.parent[static_cast<std::size_t>(b)];
      EXPECT_EQ(subproblem.instance.distance(a, b), instance.distance(pa, pb));
    }
  }
}

TEST(Decomposition, ABetterAnswerGoesBackBesideTheFixedRoute) {
  const Instance instance = three_clusters(true);
  const Plan plan = plan_of(instance, {{1, 2}, {3}, {7}});
  ASSERT_TRUE(valid(plan));
  std::vector<int> fixed_sizes;
  const SubproblemSolver solve = [&](const Instance& subproblem, int) {
    fixed_sizes.push_back(instance.num_targets() - subproblem.num_targets());
    Solution answer;
    // Only the problem without the east route (targets 1 and 2) gets a good answer.
    if (!subproblem.target_with_source_id(1).has_value()) {
      answer.routes.push_back(Route{sub_targets(subproblem, {3, 4})});
      answer.routes.push_back(Route{sub_targets(subproblem, {5, 6})});
    }
    return answer;
  };
  SolvedRoutes solved;
  const std::optional<Plan> resolved = resolve_around_each_route(plan, solve, Deadline(), solved);
  EXPECT_EQ(fixed_sizes, (std::vector<int>{2, 1, 1}));  // one subproblem per non-empty route
  ASSERT_TRUE(resolved.has_value());
  EXPECT_TRUE(valid(*resolved));
  EXPECT_EQ(resolved->score(), 30);
  EXPECT_EQ(resolved->route_of(1), resolved->route_of(2));
  EXPECT_EQ(solved, (SolvedRoutes{{1, 2}, {3}, {7}}));
}

// A subproblem is fixed by its route alone: a route solved around once is not solved around again,
// in whatever order it is flown.
TEST(Decomposition, ARouteAlreadySolvedAroundIsSkipped) {
  const Instance instance = three_clusters(true);
  int calls = 0;
  const SubproblemSolver count = [&](const Instance&, int) {
    ++calls;
    return Solution{};
  };
  SolvedRoutes solved;
  EXPECT_FALSE(resolve_around_each_route(plan_of(instance, {{1, 2}, {3}, {}}), count, Deadline(), solved));
  EXPECT_EQ(calls, 2);
  EXPECT_FALSE(resolve_around_each_route(plan_of(instance, {{2, 1}, {4}, {3}}), count, Deadline(), solved));
  EXPECT_EQ(calls, 3);  // only the problem without {4}
}

TEST(Decomposition, AnAnswerThatIsNoBetterOrTooLongIsRefused) {
  const Instance instance = three_clusters(true);
  const Plan plan = plan_of(instance, {{1, 2}, {3, 4}, {7}});
  const SubproblemSolver nothing = [](const Instance&, int) { return Solution{}; };
  SolvedRoutes solved;
  EXPECT_FALSE(resolve_around_each_route(plan, nothing, Deadline(), solved).has_value());
  // Every target on one route scores more, but no UAV can fly it.
  const SubproblemSolver too_long = [](const Instance& subproblem, int) {
    Solution answer;
    Route all;
    for (NodeIndex t = subproblem.first_target(); t <= subproblem.last_target(); ++t) all.targets.push_back(t);
    answer.routes.push_back(all);
    return answer;
  };
  solved.clear();
  EXPECT_FALSE(resolve_around_each_route(plan, too_long, Deadline(), solved).has_value());
}

// Ranges too short for all targets, and a search that stalls soon, so that the decomposition runs.
Instance tight_instance(int trial) {
  Rng rng(static_cast<Seed>(12 + trial));
  return random_instance(rng, 40, 3 + trial, 0.6, trial == 1);
}
MmasLsParams stalling_soon() {
  MmasLsParams params;
  params.stall_iterations = 15;
  params.decomposition_stall = 10;
  return params;
}
// Seed 5 throughout.
SolveResult solve(const Instance& instance, const MmasLsParams& params, int threads) {
  return solve_mmas_ls(instance, params, 5, threads);
}

TEST(Decomposition, TheSolverThatDecomposesIsTheSameForOneAndTwoThreads) {
  for (int trial = 0; trial < 2; ++trial) {
    const Instance instance = tight_instance(trial);
    const SolveResult results[2] = {solve(instance, stalling_soon(), 1), solve(instance, stalling_soon(), 2)};
    ASSERT_GE(results[0].stats.details.at("decompositions").get<int>(), 1) << "trial " << trial;
    ASSERT_EQ(results[0].solution.routes.size(), results[1].solution.routes.size());
    for (std::size_t r = 0; r < results[0].solution.routes.size(); ++r) {
      EXPECT_EQ(results[0].solution.routes[r].targets, results[1].solution.routes[r].targets);
    }
    EXPECT_EQ(results[0].stats.iterations, results[1].stats.iterations);
    for (const char* figure : {"decompositions", "decomposition_gains", "best_iteration"}) {
      EXPECT_EQ(results[0].stats.details.at(figure), results[1].stats.details.at(figure)) << figure;
    }
    ASSERT_TRUE(uavcover::testing::valid(Plan::from_solution(instance, results[0].solution)));
  }
}

TEST(Decomposition, OffMeansNoNestedRun) {
  const Instance instance = tight_instance(0);
  MmasLsParams params = stalling_soon();
  ASSERT_GE(solve(instance, params, 1).stats.details.at("decompositions").get<int>(), 1);
  params.decomposition = false;
  EXPECT_EQ(solve(instance, params, 1).stats.details.at("decompositions").get<int>(), 0);
}

// Each nested run stops 1.5 iterations per reachable target of its subproblem (rounded down) after
// its best, at least 100: a subproblem with 75 reachable targets, as the problems without a route
// of a 100-target Chao instance have, gets 112 (2n was 150).
TEST(Decomposition, NestedRunsStallForOneAndAHalfIterationsPerTarget) {
  EXPECT_EQ(default_decomposition_stall(75), 112);
  EXPECT_EQ(default_decomposition_stall(98), 147);
  EXPECT_EQ(default_decomposition_stall(67), 100);
  EXPECT_EQ(default_decomposition_stall(10), 100);
}

// With 5 UAVs and more the problem without one route is nearly the whole one: no decomposition.
TEST(Decomposition, NotFromFiveUavsOn) {
  Rng rng(14);
  const Instance instance = random_instance(rng, 60, 5, 0.6, false);
  const SolveResult result = solve(instance, stalling_soon(), 1);
  ASSERT_LT(objective(instance, result.solution).score, *result.stats.bound);  // it stalled
  EXPECT_EQ(result.stats.details.at("decompositions").get<int>(), 0);
}

}  // namespace
}  // namespace uavcover::mmas_ls
