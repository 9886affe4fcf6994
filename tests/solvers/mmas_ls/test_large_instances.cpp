// mmas-ls's large-instance path (solvers/mmas_ls/large_instance.h): on a uniform instance just above
// the switch, the k-d tree neighbour lists agree with the exact ones, the screened unrouted sets are
// the targets near each route, the sparse colony builds feasible ants, and the solver returns
// validated solutions better than NN, the same for any thread count. Iteration caps, not timings.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "models/random.h"
#include "solvers/mmas_ls/colony.h"
#include "solvers/mmas_ls/large_instance.h"
#include "solvers/mmas_ls/local_search.h"
#include "solvers/mmas_ls/mmas_ls_solver.h"
#include "solvers/mmas_ls/neighbours.h"
#include "solvers/nn/nn_solver.h"
#include "tests/solvers/mmas_ls/plans.h"
#include "validation/validator.h"

namespace uavcover {
namespace {

using routes::Plan;

// `targets` targets at integer points of [0, 1000]², unit scores, the base at the centre (as
// `uavcover generate` makes them), 10 UAVs and the range at `range_factor` x CD.
Instance uniform_instance(int targets, double range_factor, std::uint64_t seed = 1) {
  Rng rng(seed);
  InstanceBuilder builder;
  builder.name("uniform");
  builder.add_node(0, Point{500.0, 500.0}, 0);
  for (int t = 1; t <= targets; ++t) {
    builder.add_node(t, Point{static_cast<double>(rng.below(1001)), static_cast<double>(rng.below(1001))}, 1);
  }
  builder.add_node(targets + 1, Point{500.0, 500.0}, 0);
  builder.fleet(10, 1.0);
  const Instance draft = builder.build();
  return draft.with_fleet(10, range_factor * draft.critical_distance());
}

constexpr int kJustAbove = mmas_ls::kLargeInstanceTargets + 100;
// About 1 % of the targets per UAV at this size (scripts/bench-scale's range_for).
constexpr double kRangeFactor = 0.40;

ValidationReport validate(const Instance& instance, const Solution& solution) {
  ClaimedSolution claimed;
  for (const Route& route : solution.routes) claimed.routes.push_back(route.targets);
  return validate_solution(instance, claimed);
}

SolveResult solve(const Instance& instance, const MmasLsParams& params, int threads) {
  return uavcover::testing::solve_mmas_ls(instance, params, 7, threads);
}

TEST(MmasLsLargeInstances, SwitchSitsAboveTheThreshold) {
  EXPECT_FALSE(mmas_ls::is_large_instance(uniform_instance(mmas_ls::kLargeInstanceTargets, kRangeFactor)));
  EXPECT_TRUE(mmas_ls::is_large_instance(uniform_instance(mmas_ls::kLargeInstanceTargets + 1, kRangeFactor)));
}

TEST(MmasLsLargeInstances, TreeNeighbourListsArePrefixesOfTheExactLists) {
  const Instance instance = uniform_instance(kJustAbove, kRangeFactor);
  ASSERT_TRUE(mmas_ls::is_large_instance(instance));
  const int count = 12;
  const mmas_ls::NearestTargetLists lists = mmas_ls::nearest_targets(instance, count);
  ASSERT_EQ(lists.size(), static_cast<std::size_t>(instance.num_nodes()));
  std::size_t total = 0;
  std::vector<NodeIndex> exact;
  for (NodeIndex node = 0; node < instance.num_nodes(); ++node) {
    // The exact list by a full sort, (distance, index) order, as below the threshold.
    exact.clear();
    for (NodeIndex t = instance.first_target(); t <= instance.last_target(); ++t) {
      if (t != node) exact.push_back(t);
    }
    std::sort(exact.begin(), exact.end(), [&](NodeIndex a, NodeIndex b) {
      const Distance da = instance.distance(node, a);
      const Distance db = instance.distance(node, b);
      return da != db ? da < db : a < b;
    });
    const auto& list = lists[static_cast<std::size_t>(node)];
    ASSERT_LE(list.size(), static_cast<std::size_t>(count));
    for (std::size_t k = 0; k < list.size(); ++k) ASSERT_EQ(list[k], exact[k]) << "node " << node << " entry " << k;
    total += list.size();
  }
  // Not vacuous: integer points tie often, which cuts some lists short, but most are full.
  EXPECT_GT(total, static_cast<std::size_t>(instance.num_nodes()) * count * 3 / 4);
  EXPECT_TRUE(mmas_ls::symmetric_distances(instance));
}

TEST(MmasLsLargeInstances, ScreenKeepsTheUnroutedTargetsNearEachRoute) {
  const Instance instance = uniform_instance(kJustAbove, kRangeFactor);
  const Plan plan = Plan::from_solution(instance, nearest_neighbour_routes(instance));
  const int neighbours = 12;
  const mmas_ls::NearestTargetLists lists = mmas_ls::nearest_targets(instance, neighbours);
  mmas_ls::UnroutedScreen screen(plan, &lists);
  for (int r = 0; r < plan.num_routes(); ++r) {
    ASSERT_GT(plan.route_size(r), 0);
    // Expected: every unrouted target in a list of the route's nodes or the depots.
    std::vector<NodeIndex> expected;
    std::vector<NodeIndex> nodes = plan.route(r);
    nodes.push_back(Instance::start_depot());
    nodes.push_back(instance.end_depot());
    for (NodeIndex node : nodes) {
      for (NodeIndex u : lists[static_cast<std::size_t>(node)]) {
        if (!plan.is_routed(u) && fits_range(instance.round_trip(u), instance.flight_range())) expected.push_back(u);
      }
    }
    std::sort(expected.begin(), expected.end());
    expected.erase(std::unique(expected.begin(), expected.end()), expected.end());
    EXPECT_EQ(screen.for_route(r), expected) << "route " << r;
    EXPECT_FALSE(expected.empty());
    EXPECT_LT(expected.size(), plan.unrouted().size() / 4) << "the screen should cut the unrouted set";
    for (NodeIndex u : expected) EXPECT_TRUE(screen.tries(r, u));
  }
  // Without lists (small instances) nothing is screened out.
  mmas_ls::UnroutedScreen none(plan, nullptr);
  EXPECT_EQ(none.for_route(0), plan.unrouted());
  EXPECT_EQ(none.on_some_route(), plan.unrouted());
}

TEST(MmasLsLargeInstances, SparseColonyBuildsFeasibleAntsInLinearMemory) {
  const Instance instance = uniform_instance(kJustAbove, kRangeFactor);
  const MmasLsParams params;
  mmas_ls::Colony colony(instance, params);
  ASSERT_TRUE(colony.sparse());
  // n · candidates slots, not n²: under a tenth of the dense tables at this size.
  EXPECT_LT(mmas_ls::Colony::table_bytes(instance, params), 3.0 * 8.0 * instance.num_nodes() * instance.num_nodes() / 10);
  colony.reset(100);
  colony.prepare();
  Rng rng(3);
  const Plan ant = colony.construct(rng);
  EXPECT_TRUE(validate(instance, ant.to_solution()).ok());
  EXPECT_GT(ant.covered(), 0);
  // Deposits land on candidate arcs; the others all keep the evaporated, clamped off-table value.
  colony.update(ant, ant.score());
  const NodeIndex first = ant.route(0).front();
  EXPECT_GT(colony.tau(Instance::start_depot(), first), colony.tau_min());
}

TEST(MmasLsLargeInstances, BetterThanNearestNeighbourWithASmallIterationCap) {
  const Instance instance = uniform_instance(kJustAbove, kRangeFactor);
  const Solution nn = nearest_neighbour_routes(instance);
  MmasLsParams params;
  params.iterations = 3;
  const SolveResult result = solve(instance, params, 1);
  const ValidationReport report = validate(instance, result.solution);
  ASSERT_TRUE(report.ok()) << report.summary();
  const ValidationReport nn_report = validate(instance, nn);
  ASSERT_TRUE(nn_report.ok());
  EXPECT_EQ(result.stats.details.value("large_instance", false), true);
  const Objective nn_objective{nn_report.score, nn_report.total_distance};
  const Objective objective{report.score, report.total_distance};
  EXPECT_TRUE(is_better(objective, nn_objective)) << "mmas-ls " << objective.score << " vs NN " << nn_objective.score;
}

TEST(MmasLsLargeInstances, SameResultWhateverTheThreadCount) {
  const Instance instance = uniform_instance(kJustAbove, kRangeFactor, 2);
  MmasLsParams params;
  params.iterations = 2;
  const SolveResult one = solve(instance, params, 1);
  const SolveResult two = solve(instance, params, 2);
  ASSERT_EQ(one.solution.routes.size(), two.solution.routes.size());
  for (std::size_t r = 0; r < one.solution.routes.size(); ++r) {
    EXPECT_EQ(one.solution.routes[r].targets, two.solution.routes[r].targets) << "route " << r;
  }
}

}  // namespace
}  // namespace uavcover
