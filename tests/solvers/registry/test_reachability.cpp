// Which targets some route could visit: the shortcut for rules that keep the triangle inequality
// gives the same set as the shortest paths, and a bound asked for under a deadline gives up instead
// of running past it (the MIP's `--time-limit` on 10 000 targets ended at 18 s before).
#include <gtest/gtest.h>

#include <optional>
#include <vector>

#include "models/random.h"
#include "solvers/reachability.h"
#include "tests/solvers/registry/solver_runs.h"

namespace uavcover {
namespace {

Instance random_instance(int targets, DistanceRule rule, double range_cd, Seed seed) {
  Rng rng(seed);
  InstanceBuilder builder;
  const auto coordinate = [&] { return static_cast<double>(rng.below(50)); };
  const Point base{coordinate(), coordinate()};
  builder.add_node(0, base, 0);
  for (int k = 1; k <= targets; ++k) builder.add_node(k, {coordinate(), coordinate()}, 1 + static_cast<Score>(k % 3));
  builder.add_node(0, base, 0);
  const Instance draft = builder.distance_rule(rule).fleet(2, 1.0).build();
  return draft.with_fleet(2, range_cd * draft.critical_distance());
}

// The targets whose shortest-path round trip fits, computed the long way.
std::vector<NodeIndex> by_shortest_paths(const Instance& instance) {
  const auto from_start = shortest_paths_from(instance, Instance::start_depot(), false);
  const auto to_end = shortest_paths_from(instance, instance.end_depot(), true);
  std::vector<NodeIndex> routable;
  for (NodeIndex t = instance.first_target(); t <= instance.last_target(); ++t) {
    const auto i = static_cast<std::size_t>(t);
    if (fits_range(from_start[i] + to_end[i], instance.flight_range())) routable.push_back(t);
  }
  return routable;
}

DistanceRule rule_of(CoordinateMetric metric, DistanceRounding rounding) {
  DistanceRule rule;
  rule.metric = metric;
  rule.rounding = rounding;
  return rule;
}

// Three targets in a line: a cheap leg 0-1-2 makes target 2 routable though its own round trip does
// not fit (d(0,2) = 10 but d(0,1) + d(1,2) = 2).
Instance shortcut_instance() {
  DistanceMatrix matrix(5, 5);
  matrix << 0, 1, 10, 3, 0,  //
      1, 0, 1, 3, 1,         //
      10, 1, 0, 3, 10,       //
      3, 3, 3, 0, 3,         //
      0, 1, 10, 3, 0;
  InstanceBuilder builder;
  builder.add_node(0, 0).add_node(1, 1).add_node(2, 5).add_node(3, 1).add_node(0, 0);
  return builder.distances(matrix).fleet(1, 6.0).build();
}

TEST(Reachability, TheTriangleRulesAreThePlaneMetricsUnroundedOrRoundedUp) {
  EXPECT_TRUE(keeps_triangle_inequality(random_instance(5, rule_of(CoordinateMetric::euclidean, DistanceRounding::none), 1, 1)));
  EXPECT_TRUE(keeps_triangle_inequality(random_instance(5, rule_of(CoordinateMetric::euclidean, DistanceRounding::ceil), 1, 1)));
  EXPECT_TRUE(keeps_triangle_inequality(random_instance(5, rule_of(CoordinateMetric::att, DistanceRounding::none), 1, 1)));
  EXPECT_FALSE(keeps_triangle_inequality(random_instance(5, rule_of(CoordinateMetric::euclidean, DistanceRounding::nint), 1, 1)));
  EXPECT_FALSE(keeps_triangle_inequality(random_instance(5, rule_of(CoordinateMetric::euclidean, DistanceRounding::floor), 1, 1)));
  EXPECT_FALSE(keeps_triangle_inequality(random_instance(5, rule_of(CoordinateMetric::geo, DistanceRounding::geo_truncate), 1, 1)));
  EXPECT_FALSE(keeps_triangle_inequality(shortcut_instance()));
}

TEST(Reachability, TheShortcutGivesTheShortestPathsSet) {
  for (const auto rounding : {DistanceRounding::none, DistanceRounding::ceil, DistanceRounding::nint, DistanceRounding::floor}) {
    for (const double range_cd : {0.3, 0.6, 1.0}) {
      for (Seed seed = 1; seed <= 5; ++seed) {
        const Instance instance = random_instance(60, rule_of(CoordinateMetric::euclidean, rounding), range_cd, seed);
        EXPECT_EQ(routable_targets(instance), by_shortest_paths(instance))
            << "rounding " << static_cast<int>(rounding) << " range " << range_cd << " seed " << seed;
      }
    }
  }
}

TEST(Reachability, AShortcutMakesATargetRoutable) {
  const Instance instance = shortcut_instance();
  EXPECT_EQ(instance.reachable_targets(), (std::vector<NodeIndex>{1, 3}));
  EXPECT_EQ(routable_targets(instance), (std::vector<NodeIndex>{1, 2, 3}));
  EXPECT_EQ(routable_score(instance), 7);
}

TEST(Reachability, ABoundUnderAnExpiredDeadlineGivesUpAndOneWithTimeIsTheSame) {
  const Instance instance = shortcut_instance();
  EXPECT_EQ(routable_score(instance, Deadline(1e-9)), std::nullopt);
  EXPECT_EQ(routable_score(instance, Deadline(60.0)), std::optional<Score>(7));
  // The shortcut needs no paths, so no deadline stops it.
  const Instance plane = random_instance(40, rule_of(CoordinateMetric::euclidean, DistanceRounding::none), 0.4, 3);
  EXPECT_EQ(routable_score(plane, Deadline(1e-9)), std::optional<Score>(routable_score(plane)));
}

// A MIP whose deadline has passed before preprocessing returns NN's routes and a valid bound at once.
TEST(Reachability, AMipCutShortInPreprocessingKeepsAValidBound) {
  for (const auto rounding : {DistanceRounding::none, DistanceRounding::nint}) {
    const Instance instance = random_instance(300, rule_of(CoordinateMetric::euclidean, rounding), 0.5, 7);
    const SolveResult result = testing::solve_with("mip", instance, 1, Deadline(1e-9));
    const ValidationReport report = testing::validate(instance, result.solution);
    ASSERT_TRUE(report.ok()) << report.summary();
    EXPECT_EQ(result.stats.details.value("stopped_in", ""), "preprocessing");
    EXPECT_FALSE(result.stats.optimal);
    ASSERT_TRUE(result.stats.bound.has_value());
    EXPECT_GE(*result.stats.bound, static_cast<double>(report.score));
    EXPECT_LE(*result.stats.bound, static_cast<double>(instance.total_score()));
  }
}

}  // namespace
}  // namespace uavcover
