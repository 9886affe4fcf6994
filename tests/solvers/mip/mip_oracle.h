#pragma once
// What the route-stage tests check against: the exact DP's optimum, and the validator's score of
// routes given in a formulation's local numbering.
#include <vector>

#include <gtest/gtest.h>

#include "models/instance.h"
#include "solvers/exact_dp/exact_dp_solver.h"
#include "solvers/mip/top_formulation.h"
#include "solvers/registry.h"
#include "validation/validator.h"

namespace uavcover::testing {

inline Objective optimal_objective(const Instance& instance) {
  SolveContext context;
  const SolveResult result = make_exact_dp_solver({})->solve(instance, context);
  EXPECT_TRUE(result.stats.optimal);
  return objective(instance, result.solution);
}

inline Score optimum(const Instance& instance) { return optimal_objective(instance).score; }

// Fails the test when the routes do not validate.
inline Score validated_score(const Instance& instance, const mip::TopFormulation& formulation,
                             const std::vector<std::vector<int>>& routes) {
  ClaimedSolution claimed;
  for (const Route& route : mip::global_routes(formulation, routes).routes) claimed.routes.push_back(route.targets);
  const ValidationReport report = validate_solution(instance, claimed);
  EXPECT_TRUE(report.ok()) << report.summary();
  return report.score;
}

}  // namespace uavcover::testing
