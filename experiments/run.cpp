#include "experiments/run.h"

#include "solvers/registry.h"

namespace uavcover {

ClaimedSolution claim_of(const Instance& instance, const Solution& solution) {
  const SolutionFigures claimed = figures(instance, solution);
  ClaimedSolution result = claim(solution);
  result.covered = claimed.covered;
  result.score = claimed.score;
  result.total_distance = claimed.total_distance;
  result.route_lengths = claimed.route_lengths;
  return result;
}

void check_solvers(const std::vector<std::string>& names, const SolverOptions& options) {
  for (const std::string& name : names) make_solver(name, options);
}

ValidatedRun run_validated(const Instance& instance, const SolverOptions& options, const RunSpec& spec) {
  if (spec.threads < 1) throw std::invalid_argument("--threads must be at least 1");
  auto solver = make_solver(spec.solver, options);
  Rng rng(spec.seed);
  SolveContext context;
  context.seed = spec.seed;
  context.rng = &rng;
  context.deadline = Deadline(spec.time_limit_s, spec.stop_flag);
  context.progress = spec.progress;
  context.threads = spec.threads;
  context.trace = spec.trace;

  ValidatedRun run;
  run.parameters = solver->parameters();
  run.result = solver->solve(instance, context);
  run.wall_s = context.deadline.elapsed_s();
  run.stop_requested = context.deadline.stop_requested();
  run.result.solution = without_empty_routes(std::move(run.result.solution));
  run.report = validate_solution(instance, claim_of(instance, run.result.solution));
  if (!run.report.ok()) {
    throw InfeasibleSolution("solver '" + spec.solver + "' returned an infeasible solution on " +
                             instance.name() + ": " + run.report.summary());
  }
  if (run.result.stats.bound && static_cast<double>(run.report.score) > *run.result.stats.bound + 1e-6) {
    throw InfeasibleSolution("solver '" + spec.solver + "' reports a bound " +
                             std::to_string(*run.result.stats.bound) + " below its own score " +
                             std::to_string(run.report.score) + " on " + instance.name());
  }
  return run;
}

}  // namespace uavcover
