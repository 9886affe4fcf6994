// The route pool's recombination: what CBC picks is a feasible plan (checked by the independent
// validator), never worse in score than the incumbent it starts from, shared targets kept once,
// and the same pool gives the same plan.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "models/random.h"
#include "solvers/deadline.h"
#include "solvers/mmas_ls/colony.h"
#include "solvers/mmas_ls/local_search.h"
#include "solvers/mmas_ls/route_pool.h"
#include "solvers/routes/plan.h"
#include "tests/solvers/mmas_ls/plans.h"
#include "tests/solvers/mmas_ls/random_instances.h"
#include "validation/validator.h"

namespace uavcover::mmas_ls {
namespace {

using uavcover::testing::plan_of;
using uavcover::testing::random_instance;
using uavcover::testing::valid;

// Targets on a line at x = 1..6 from a base at 0, unit scores, 2 UAVs of range 8: a route can reach
// at most x = 4 and back.
Instance line_instance() {
  InstanceBuilder builder;
  builder.name("line");
  builder.add_node(0, Point{0.0, 0.0}, 0);
  for (int t = 1; t <= 6; ++t) builder.add_node(t, Point{static_cast<double>(t), 0.0}, 1);
  builder.add_node(7, Point{0.0, 0.0}, 0);
  builder.fleet(2, 8.0);
  return builder.build();
}

TEST(RoutePool, EmptyPoolGivesNothing) {
  const Instance instance = line_instance();
  RoutePool pool(10);
  EXPECT_FALSE(pool.recombine(Plan(instance), Deadline(), 100).has_value());
}

// Two 5-score targets east of the base, two west, a 1-score one between them.
Instance two_sides_instance() {
  InstanceBuilder builder;
  builder.name("two-sides");
  builder.add_node(0, Point{0.0, 0.0}, 0);
  builder.add_node(1, Point{3.0, 0.0}, 5);   // east
  builder.add_node(2, Point{3.0, 1.0}, 5);
  builder.add_node(3, Point{-3.0, 0.0}, 5);  // west
  builder.add_node(4, Point{-3.0, 1.0}, 5);
  builder.add_node(5, Point{0.0, 1.0}, 1);   // near the base, on both plans' routes
  builder.add_node(6, Point{0.0, 0.0}, 0);
  builder.fleet(2, 8.0);
  return builder.build();
}

TEST(RoutePool, CombinesRoutesOfDifferentPlansAndKeepsSharedTargetsOnce) {
  const Instance instance = two_sides_instance();
  // Each plan has one good route and one poor one; together the good ones serve 21 of 21.
  const Plan east = plan_of(instance, {{5, 2, 1}, {}});
  const Plan west = plan_of(instance, {{3, 4, 5}, {}});
  ASSERT_TRUE(valid(east));
  ASSERT_TRUE(valid(west));
  RoutePool pool(10);
  pool.add(east);
  pool.add(west);
  EXPECT_EQ(pool.size(), 2U);
  const auto combined = pool.recombine(east, Deadline(), 100);
  ASSERT_TRUE(combined.has_value());
  EXPECT_TRUE(valid(*combined));
  EXPECT_EQ(combined->score(), 21);
  EXPECT_EQ(combined->covered(), 5);  // target 5 once
  EXPECT_EQ(pool.added_since_recombination(), 0U);
}

// With a column cap CBC sees the incumbent's routes and then the routes of the best plans, not the
// newest: an older route of an 11-score plan beats a newer one of a 5-score plan.
TEST(RoutePool, ColumnCapKeepsTheIncumbentAndRanksRoutesByTheirBestPlan) {
  const Instance instance = two_sides_instance();
  const Plan east = plan_of(instance, {{5, 2, 1}, {}});
  const Plan west = plan_of(instance, {{3, 4, 5}, {}});
  const Plan poor = plan_of(instance, {{3}, {}});
  const auto pool_of_three = [&] {
    RoutePool pool(10);
    pool.add(west);
    pool.add(east);
    pool.add(poor);
    return pool;
  };
  RoutePool capped = pool_of_three();
  const auto two = capped.recombine(east, Deadline(), 100, 2);
  ASSERT_TRUE(two.has_value());
  EXPECT_TRUE(valid(*two));
  EXPECT_EQ(two->score(), 21);  // east + west; east + the poor route would give 16
  EXPECT_EQ(capped.columns_offered(), 2);
  RoutePool alone = pool_of_three();
  const auto one = alone.recombine(east, Deadline(), 100, 1);
  ASSERT_TRUE(one.has_value());
  EXPECT_EQ(one->score(), 11);  // only the incumbent's route
  RoutePool whole = pool_of_three();
  ASSERT_TRUE(whole.recombine(east, Deadline(), 100, 0).has_value());
  EXPECT_EQ(whole.columns_offered(), 3);
}

TEST(RoutePool, HoldsOneEntryPerSetAndForgetsTheOldestBeyondCapacity) {
  const Instance instance = line_instance();
  RoutePool pool(4);
  pool.add(plan_of(instance, {{2, 1}, {}}));
  pool.add(plan_of(instance, {{1, 2}, {}}));  // the same set of targets
  EXPECT_EQ(pool.size(), 1U);
  for (int t = 1; t <= 4; ++t) pool.add(plan_of(instance, {{static_cast<NodeIndex>(t)}, {}}));
  EXPECT_LE(pool.size(), 4U);
  EXPECT_GE(pool.size(), 2U);
}

TEST(RoutePool, RecombinationIsFeasibleNoWorseAndDeterministicOnRandomInstances) {
  for (int trial = 0; trial < 12; ++trial) {
    Rng rng(900 + static_cast<Seed>(trial));
    const Instance instance = random_instance(rng, 12 + trial * 3, 2 + trial % 3, 0.6 + 0.1 * (trial % 4), trial % 2 == 0);
    MmasLsParams params;
    Colony colony(instance, params);
    colony.reset(1);
    colony.prepare();
    const LocalSearch search(instance, params.neighbours);
    RoutePool pool(500);
    Plan best(instance);
    for (int k = 0; k < 10; ++k) {
      Rng ant_rng = Rng::derive(7, static_cast<std::uint64_t>(trial), static_cast<std::uint64_t>(k));
      Plan plan = colony.construct(ant_rng);
      search.run(plan);
      ASSERT_TRUE(valid(plan));
      pool.add(plan);
      if (is_better(plan.objective(), best.objective())) best = plan;
    }
    RoutePool copy = pool;
    const auto combined = pool.recombine(best, Deadline(), 200);
    ASSERT_TRUE(combined.has_value()) << "trial " << trial;
    EXPECT_TRUE(valid(*combined)) << "trial " << trial;
    EXPECT_GE(combined->score(), best.score()) << "trial " << trial;
    const auto again = copy.recombine(best, Deadline(), 200);
    ASSERT_TRUE(again.has_value());
    EXPECT_EQ(again->to_solution().routes.size(), combined->to_solution().routes.size());
    for (int r = 0; r < combined->num_routes(); ++r) EXPECT_EQ(again->route(r), combined->route(r));
  }
}

}  // namespace
}  // namespace uavcover::mmas_ls
