#include <gtest/gtest.h>

#include "solvers/nn/nn_solver.h"
#include "solvers/registry.h"
#include "validation/validator.h"

namespace uavcover {
namespace {

// Base at the origin; targets on a line and one off to the side:
//   A(1,0) B(2,0) C(4,0) D(0,3)
Instance line_instance(int uavs, Distance range) {
  InstanceBuilder builder;
  builder.add_node(1, {0, 0}, 0);
  builder.add_node(2, {1, 0}, 1).add_node(3, {2, 0}, 1).add_node(4, {4, 0}, 1).add_node(5, {0, 3}, 1);
  builder.add_node(1, {0, 0}, 0).fleet(uavs, range);
  return builder.build();
}

std::vector<std::vector<NodeIndex>> routes_of(const Solution& solution) {
  std::vector<std::vector<NodeIndex>> routes;
  for (const Route& route : solution.routes) routes.push_back(route.targets);
  return routes;
}

TEST(NearestNeighbour, HandComputedRoutes) {
  // Range 8: UAV 1 flies A (1), B (2), C (4) and must return (4 back: 8 in all); D needs 6 more.
  // UAV 2 then takes D (0 -> D -> 0 = 6).
  const Instance instance = line_instance(2, 8.0);
  const Solution solution = nearest_neighbour_routes(instance);
  EXPECT_EQ(routes_of(solution), (std::vector<std::vector<NodeIndex>>{{1, 2, 3}, {4}}));
}

TEST(NearestNeighbour, SkipsTheNearestWhenItCannotReturn) {
  // Range 7: after A and B (at 2 flown), C needs 2 + 4 back = 8 > 7 - 2; the next nearest
  // feasible is D: from B, d = sqrt(13) = 3.61, then 3 home: 2 + 3.61 + 3 = 8.61 > 7: none; return.
  const Instance instance = line_instance(1, 7.0);
  const Solution solution = nearest_neighbour_routes(instance);
  EXPECT_EQ(routes_of(solution), (std::vector<std::vector<NodeIndex>>{{1, 2}}));
}

TEST(NearestNeighbour, TiesGoToTheLowerIndex) {
  InstanceBuilder builder;
  builder.add_node(1, {0, 0}, 0).add_node(2, {0, 1}, 1).add_node(3, {1, 0}, 1).add_node(4, {0, -1}, 1);
  builder.add_node(1, {0, 0}, 0).fleet(3, 2.0);
  const Solution solution = nearest_neighbour_routes(builder.build());
  EXPECT_EQ(routes_of(solution), (std::vector<std::vector<NodeIndex>>{{1}, {2}, {3}}));
}

TEST(NearestNeighbour, StopsWhenNothingIsReachable) {
  const Instance instance = line_instance(3, 1.0);  // every round trip is at least 2
  EXPECT_TRUE(nearest_neighbour_routes(instance).routes.empty());
}

TEST(NearestNeighbour, DistinctEndDepot) {
  // Start (0,0), end (4,0); range 4 allows only targets on the segment.
  InstanceBuilder builder;
  builder.add_node(0, {0, 0}, 0).add_node(1, {1, 0}, 5).add_node(2, {2, 1}, 5).add_node(3, {3, 0}, 5);
  builder.add_node(4, {4, 0}, 0).fleet(1, 4.0);
  const Instance instance = builder.build();
  EXPECT_FALSE(instance.closed_tours());
  const Solution solution = nearest_neighbour_routes(instance);
  EXPECT_EQ(routes_of(solution), (std::vector<std::vector<NodeIndex>>{{1, 3}}));
}

// Base (0,0), A (2,0), C (5,0), D (0,3), range 9. From A the nearest target is C (3), but
// 2 + 3 + 5 = 10 > 9; D (3.61 away, 3 from home) still fits: 2 + 3.61 + 3 = 8.61.
Instance detour_instance(int uavs) {
  InstanceBuilder builder;
  builder.add_node(1, {0, 0}, 0).add_node(2, {2, 0}, 1).add_node(3, {5, 0}, 1).add_node(4, {0, 3}, 1);
  builder.add_node(1, {0, 0}, 0).fleet(uavs, 9.0);
  return builder.build();
}

TEST(NearestNeighbour, ReadLiterallyGoesHomeWhenTheNearestIsOutOfReach) {
  const Instance one = detour_instance(1);
  EXPECT_EQ(routes_of(nearest_neighbour_routes(one)), (std::vector<std::vector<NodeIndex>>{{1, 3}}));
  EXPECT_EQ(routes_of(nearest_neighbour_routes(one, NnRule::nearest_then_home)),
            (std::vector<std::vector<NodeIndex>>{{1}}));
  // The second UAV takes D (nearer than C from the base) and then goes home: C is out of reach.
  EXPECT_EQ(routes_of(nearest_neighbour_routes(detour_instance(2), NnRule::nearest_then_home)),
            (std::vector<std::vector<NodeIndex>>{{1}, {3}}));
  // Where the nearest target is always in reach, both readings fly the same routes.
  const Instance line = line_instance(2, 8.0);
  EXPECT_EQ(routes_of(nearest_neighbour_routes(line, NnRule::nearest_then_home)),
            routes_of(nearest_neighbour_routes(line)));
}

TEST(NearestNeighbour, TheRuleIsASolverOptionWithCheckedNames) {
  SolverOptions options;
  options.nn.rule = parse_nn_rule("nearest-then-home");
  EXPECT_EQ(make_solver("nn", options)->parameters().at("rule"), "nearest-then-home");
  SolveContext context;
  EXPECT_EQ(routes_of(make_solver("nn", options)->solve(detour_instance(1), context).solution),
            (std::vector<std::vector<NodeIndex>>{{1}}));
  for (const auto& name : nn_rule_names()) EXPECT_EQ(to_string(parse_nn_rule(name)), name);
  EXPECT_THROW(parse_nn_rule("literal"), std::invalid_argument);
}

TEST(NearestNeighbour, SolverThroughTheRegistryIsValid) {
  const Instance instance = line_instance(2, 8.0);
  auto solver = make_solver("nn", SolverOptions{});
  SolveContext context;
  const SolveResult result = solver->solve(instance, context);
  ClaimedSolution claimed;
  for (const Route& route : result.solution.routes) claimed.routes.push_back(route.targets);
  const ValidationReport report = validate_solution(instance, claimed);
  EXPECT_TRUE(report.ok()) << report.summary();
  EXPECT_EQ(report.covered, 4);
  EXPECT_THROW(make_solver("no-such-solver", SolverOptions{}), std::invalid_argument);
}

}  // namespace
}  // namespace uavcover
