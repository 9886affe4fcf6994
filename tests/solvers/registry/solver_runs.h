#pragma once
// Every registered solver run the same way, with budgets small enough for property tests.
#include <string>
#include <vector>

#include "solvers/registry.h"
#include "validation/validator.h"

namespace uavcover::testing {

inline SolverOptions small_budgets() {
  SolverOptions options;
  options.mmas.ants = 20;
  options.mmas.iterations = 40;
  options.mmas_ls.iterations = 60;
  return options;
}

inline SolveResult solve_with(const std::string& solver, const Instance& instance, Seed seed,
                              Deadline deadline = Deadline()) {
  auto made = make_solver(solver, small_budgets());
  SolveContext context;
  context.seed = seed;
  context.deadline = deadline;
  return made->solve(instance, context);
}

inline ValidationReport validate(const Instance& instance, const Solution& solution) {
  return validate_solution(instance, claim(solution));
}

}  // namespace uavcover::testing
