// The subset DP against a brute force that shares none of its ideas: every route order by
// permutation, every assignment of targets to UAVs by enumeration.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "models/instance.h"
#include "models/random.h"
#include "solvers/exact_dp/exact_dp_solver.h"
#include "validation/validator.h"
#include "tests/solvers/tiny_instance.h"

namespace uavcover {
namespace {

using Spec = testing::TinySpec;
using testing::make_instance;

Spec random_spec(Rng& rng, int targets) {
  Spec spec = testing::random_layout(rng, targets, [&rng] { return static_cast<Score>(1 + rng.below(9)); });
  spec.uavs = 1 + static_cast<int>(rng.below(3));
  spec.range = 8.0 + rng.uniform() * 22.0;
  return spec;
}

SolveResult solve_dp(const Instance& instance, ExactDpParams params = {}) {
  SolveContext context;
  return make_exact_dp_solver(params)->solve(instance, context);
}

ValidationReport validate(const Instance& instance, const Solution& solution) {
  ClaimedSolution claimed;
  for (const Route& route : solution.routes) claimed.routes.push_back(route.targets);
  return validate_solution(instance, claimed);
}

// Shortest route through exactly `set` (bit i = target i + 1), by trying every order.
Distance best_order_length(const Instance& instance, unsigned set) {
  std::vector<NodeIndex> nodes;
  for (NodeIndex t = instance.first_target(); t <= instance.last_target(); ++t) {
    if (set & (1u << (t - 1))) nodes.push_back(t);
  }
  if (nodes.empty()) return 0.0;
  Distance best = std::numeric_limits<Distance>::infinity();
  do {
    best = std::min(best, route_length(instance, Route{nodes}));
  } while (std::next_permutation(nodes.begin(), nodes.end()));
  return best;
}

// Every assignment of each target to one of the UAVs or to nobody.
Objective brute_force(const Instance& instance) {
  const int n = instance.num_targets();
  const int m = instance.uavs();
  std::vector<Distance> length(1u << n);
  for (unsigned set = 0; set < (1u << n); ++set) length[set] = best_order_length(instance, set);
  std::vector<int> owner(static_cast<std::size_t>(n), 0);  // 0 = nobody, k = UAV k
  Objective best{0, 0.0};
  while (true) {
    std::vector<unsigned> sets(static_cast<std::size_t>(m), 0);
    Score score = 0;
    for (int i = 0; i < n; ++i) {
      if (owner[static_cast<std::size_t>(i)] > 0) {
        sets[static_cast<std::size_t>(owner[static_cast<std::size_t>(i)] - 1)] |= 1u << i;
        score += instance.score(i + 1);
      }
    }
    bool feasible = true;
    Distance total = 0.0;
    for (unsigned set : sets) {
      feasible = feasible && fits_range(length[set], instance.flight_range());
      total += length[set];
    }
    if (feasible && is_better({score, total}, best)) best = {score, total};
    int digit = 0;
    while (digit < n && ++owner[static_cast<std::size_t>(digit)] > m) owner[static_cast<std::size_t>(digit++)] = 0;
    if (digit == n) break;
  }
  return best;
}

TEST(ExactDp, MatchesBruteForceOnTinyRandomInstances) {
  Rng rng(20240601);
  for (int trial = 0; trial < 60; ++trial) {
    const Spec spec = random_spec(rng, 1 + static_cast<int>(rng.below(7)));
    const Instance instance = make_instance(spec);
    const SolveResult result = solve_dp(instance);
    const ValidationReport report = validate(instance, result.solution);
    ASSERT_TRUE(report.ok()) << "trial " << trial << ": " << report.summary();
    const Objective expected = brute_force(instance);
    EXPECT_EQ(report.score, expected.score) << "trial " << trial;
    EXPECT_NEAR(report.total_distance, expected.distance, 1e-9) << "trial " << trial;
    EXPECT_TRUE(result.stats.optimal);
    ASSERT_TRUE(result.stats.bound.has_value());
    EXPECT_EQ(*result.stats.bound, static_cast<double>(expected.score));
  }
}

TEST(ExactDp, HandExample) {
  // Base at the origin; two targets on the x axis, one far up the y axis.
  Spec spec;
  spec.targets = {{1.0, 0.0}, {2.0, 0.0}, {0.0, 5.0}};
  spec.scores = {1, 1, 1};
  spec.uavs = 1;
  spec.range = 4.5;  // 0 -> (1,0) -> (2,0) -> 0 is 4; (0,5) needs 10
  const Instance one = make_instance(spec);
  const SolveResult first = solve_dp(one);
  ASSERT_EQ(first.solution.routes.size(), 1u);
  EXPECT_EQ(objective(one, first.solution).score, 2);
  EXPECT_NEAR(objective(one, first.solution).distance, 4.0, 1e-12);

  spec.uavs = 2;
  spec.range = 10.0;  // exactly the far target's round trip: it fits
  const Instance two = make_instance(spec);
  const SolveResult second = solve_dp(two);
  EXPECT_EQ(objective(two, second.solution).score, 3);
  EXPECT_NEAR(objective(two, second.solution).distance, 14.0, 1e-12);
  EXPECT_TRUE(validate(two, second.solution).ok());
}

TEST(ExactDp, DistinctDepotsAndWeightedScores) {
  // Start (0,0), end (4,0); a high-value detour target and two cheap ones on the way.
  Spec spec;
  spec.closed = false;
  spec.end = {4.0, 0.0};
  spec.targets = {{1.0, 0.0}, {3.0, 0.0}, {2.0, 3.0}};
  spec.scores = {1, 1, 5};
  spec.uavs = 1;
  spec.range = 2.0 * std::hypot(2.0, 3.0);  // just the detour: 0 -> (2,3) -> end
  const Instance instance = make_instance(spec);
  const SolveResult result = solve_dp(instance);
  ASSERT_EQ(result.solution.routes.size(), 1u);
  EXPECT_EQ(result.solution.routes[0].targets, std::vector<NodeIndex>{3});
  EXPECT_EQ(objective(instance, result.solution).score, 5);
}

TEST(ExactDp, RefusesTooManyReachableTargets) {
  Spec spec;
  for (int i = 0; i < 17; ++i) {
    spec.targets.push_back({1.0 + 0.1 * i, 0.0});
    spec.scores.push_back(1);
  }
  spec.range = 100.0;
  EXPECT_THROW(solve_dp(make_instance(spec)), std::invalid_argument);

  // The same targets, most of them out of range: only the reachable ones count.
  for (int i = 0; i < 12; ++i) spec.targets[static_cast<std::size_t>(i)] = {100.0 + i, 0.0};
  spec.range = 20.0;
  const Instance partly = make_instance(spec);
  const SolveResult result = solve_dp(partly);
  EXPECT_EQ(objective(partly, result.solution).score, 5);
  EXPECT_TRUE(result.stats.optimal);
}

TEST(ExactDp, RejectsBadParameters) {
  ExactDpParams params;
  params.max_targets = -1;
  EXPECT_THROW(make_exact_dp_solver(params), std::invalid_argument);
  params.max_targets = ExactDpParams::kMaxTargetsLimit + 1;
  EXPECT_THROW(make_exact_dp_solver(params), std::invalid_argument);
}

TEST(ExactDp, ExpiredDeadlineGivesAFeasibleNonOptimalAnswer) {
  Rng rng(7);
  Spec spec = random_spec(rng, 16);
  spec.range = 1000.0;  // all 16 reachable: the DP checks its deadline while it works
  spec.uavs = 2;
  const Instance instance = make_instance(spec);
  SolveContext context;
  context.deadline = Deadline(1e-9);
  const SolveResult result = make_exact_dp_solver({})->solve(instance, context);
  EXPECT_TRUE(result.stats.interrupted);
  EXPECT_FALSE(result.stats.optimal);
  EXPECT_TRUE(validate(instance, result.solution).ok());
}

// Issue 14: on a large instance the refusal comes from the O(n) count of the directly reachable
// targets, before the O(n²) shortest paths, and says what to do instead.
TEST(ExactDp, RefusesALargeInstanceBeforeItsShortestPaths) {
  InstanceBuilder builder;
  builder.add_node(0, {0, 0}, 0);
  for (int k = 1; k <= 30000; ++k) builder.add_node(k, {static_cast<double>(k % 173), static_cast<double>(k / 173)}, 1);
  builder.add_node(0, {0, 0}, 0);
  const Instance instance = builder.fleet(2, 1e6).build();
  SolveContext context;
  try {
    make_exact_dp_solver(ExactDpParams{})->solve(instance, context);
    FAIL() << "exact-dp took 30 000 reachable targets";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("has at least 30000"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("--subsample"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace uavcover
