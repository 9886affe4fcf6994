// Path relinking and the elite set: every plan a walk returns is feasible (independent validator),
// a walk can reach a plan better than both ends, the same inputs give the same plan, plan_distance
// ignores route order and direction, and the elite set stays sorted, bounded and diverse. The
// solver with relinking on is the same for one and two threads.
#include <gtest/gtest.h>

#include <vector>

#include "models/random.h"
#include "solvers/mmas_ls/colony.h"
#include "solvers/mmas_ls/local_search.h"
#include "solvers/mmas_ls/mmas_ls_solver.h"
#include "solvers/mmas_ls/path_relinking.h"
#include "solvers/routes/plan.h"
#include "tests/solvers/mmas_ls/plans.h"
#include "tests/solvers/mmas_ls/random_instances.h"
#include "validation/validator.h"

namespace uavcover::mmas_ls {
namespace {

using uavcover::testing::plan_of;
using uavcover::testing::random_instance;
using uavcover::testing::three_clusters;
using uavcover::testing::valid;

TEST(PathRelinking, PlanDistanceIgnoresRouteOrderAndDirection) {
  const Instance instance = three_clusters();
  const Plan a = plan_of(instance, {{1, 2}, {3, 4}, {}});
  const Plan b = plan_of(instance, {{4, 3}, {}, {2, 1}});
  const Plan c = plan_of(instance, {{5, 6}, {}, {}});
  EXPECT_DOUBLE_EQ(plan_distance(a, b), 0.0);
  EXPECT_DOUBLE_EQ(plan_distance(a, c), 1.0);  // no common leg
  const Plan d = plan_of(instance, {{1, 2}, {}, {}});
  EXPECT_GT(plan_distance(a, d), 0.0);
  EXPECT_LT(plan_distance(a, d), 1.0);
}

// `from` flies east and a poor one-target route; the guide flies west and north. The walk's first
// step imposes one guide route and keeps east: a plan better than both ends.
TEST(PathRelinking, WalkReachesAPlanBetterThanBothEnds) {
  const Instance instance = three_clusters();
  const LocalSearch search(instance, 12);
  // Both ends are local optima of the search only in spirit: a tiny range keeps each route to its
  // cluster, and the third UAV of `from` is idle on purpose (the walk fills it).
  const Plan from = plan_of(instance, {{1, 2}, {}, {}});
  const Plan guide = plan_of(instance, {{3, 4}, {5, 6}, {}});
  ASSERT_TRUE(valid(from));
  ASSERT_TRUE(valid(guide));
  const auto walked = relink(from, guide, search);
  ASSERT_TRUE(walked.has_value());
  EXPECT_TRUE(valid(*walked));
  EXPECT_EQ(walked->score(), 30);
  EXPECT_GT(walked->score(), std::max(from.score(), guide.score()));
}

TEST(PathRelinking, PlansDifferingInOneRouteGiveNothing) {
  const Instance instance = three_clusters();
  const LocalSearch search(instance, 12);
  const Plan a = plan_of(instance, {{1, 2}, {3, 4}, {}});
  const Plan b = plan_of(instance, {{1, 2}, {5, 6}, {}});
  EXPECT_FALSE(relink(a, b, search).has_value());
  EXPECT_FALSE(relink(a, a, search).has_value());
}

TEST(PathRelinking, WalksAreFeasibleAndDeterministicOnRandomInstances) {
  int walks = 0;
  for (int trial = 0; trial < 12; ++trial) {
    Rng rng(300 + static_cast<Seed>(trial));
    const Instance instance =
        random_instance(rng, 20 + trial * 4, 2 + trial % 3, 0.5 + 0.1 * (trial % 4), trial % 2 == 0);
    MmasLsParams params;
    Colony colony(instance, params);
    colony.reset(1);
    colony.prepare();
    const LocalSearch search(instance, params.neighbours);
    std::vector<Plan> plans;
    for (int k = 0; k < 4; ++k) {
      Rng ant_rng = Rng::derive(11, static_cast<std::uint64_t>(trial), static_cast<std::uint64_t>(k));
      Plan plan = colony.construct(ant_rng);
      search.run(plan);
      plans.push_back(plan);
    }
    for (std::size_t i = 0; i < plans.size(); ++i) {
      for (std::size_t j = 0; j < plans.size(); ++j) {
        if (i == j) continue;
        const auto walked = relink(plans[i], plans[j], search);
        if (!walked) continue;
        ++walks;
        EXPECT_TRUE(valid(*walked)) << "trial " << trial;
        const auto again = relink(plans[i], plans[j], search);
        ASSERT_TRUE(again.has_value());
        for (int r = 0; r < walked->num_routes(); ++r) EXPECT_EQ(again->route(r), walked->route(r));
      }
    }
  }
  EXPECT_GT(walks, 20);  // the walks were taken, not skipped
}

TEST(EliteSet, StaysSortedBoundedAndDiverse) {
  const Instance instance = three_clusters();
  EliteSet elite(2, 0.5);
  EXPECT_TRUE(elite.offer(plan_of(instance, {{1, 2}, {}, {}})));       // 10
  EXPECT_TRUE(elite.offer(plan_of(instance, {{3, 4}, {5, 6}, {}})));   // 20, far from the first
  EXPECT_EQ(elite.size(), 2U);
  EXPECT_EQ(elite.plans().front().score(), 20);
  // Close to the 20 (same routes but one) and not better: refused.
  EXPECT_FALSE(elite.offer(plan_of(instance, {{3, 4}, {5}, {}})));
  // Worse than the worst of a full set: refused.
  EXPECT_FALSE(elite.offer(plan_of(instance, {{1}, {}, {}})));
  // Better and close to the 20: replaces it, the set keeps its size.
  EXPECT_TRUE(elite.offer(plan_of(instance, {{3, 4}, {5, 6}, {1, 2}})));
  EXPECT_EQ(elite.size(), 2U);
  EXPECT_EQ(elite.plans().front().score(), 30);
  EXPECT_EQ(elite.plans().back().score(), 10);
}

TEST(PathRelinking, SolverWithRelinkingIsTheSameForOneAndTwoThreads) {
  Rng rng(21);
  MmasLsParams params;
  params.iterations = 160;
  params.pool_interval = 10;  // relinking comes at the recombination's stalls: make them early
  params.elite_size = 4;
  for (int trial = 0; trial < 2; ++trial) {
    const Instance instance = random_instance(rng, 45, 3, 0.6, trial == 0);
    const auto solver = make_mmas_ls_solver(params);
    SolveResult results[2];
    for (int threads = 1; threads <= 2; ++threads) {
      SolveContext context;
      context.seed = 5;
      context.threads = threads;
      results[threads - 1] = solver->solve(instance, context);
    }
    ASSERT_EQ(results[0].solution.routes.size(), results[1].solution.routes.size());
    for (std::size_t r = 0; r < results[0].solution.routes.size(); ++r) {
      EXPECT_EQ(results[0].solution.routes[r].targets, results[1].solution.routes[r].targets);
    }
    EXPECT_EQ(results[0].stats.details["relinks"], results[1].stats.details["relinks"]);
    EXPECT_EQ(results[0].stats.iterations, results[1].stats.iterations);
    ClaimedSolution claimed;
    for (const Route& route : results[0].solution.routes) claimed.routes.push_back(route.targets);
    EXPECT_TRUE(validate_solution(instance, claimed).ok());
  }
}

}  // namespace
}  // namespace uavcover::mmas_ls
