#pragma once
// Running a solver the only way results are produced in this project: make it by name, solve under
// a deadline, then pass the solution through the independent validator. A solution the validator
// rejects is never returned as a result.
#include <atomic>
#include <stdexcept>
#include <string>
#include <vector>

#include "models/instance.h"
#include "solvers/options.h"
#include "solvers/solver.h"
#include "validation/validator.h"

namespace uavcover {

struct RunSpec {
  std::string solver = "nn";
  Seed seed = 1;
  double time_limit_s = 0.0;  // <= 0: none
  int threads = 1;
  const std::atomic<bool>* stop_flag = nullptr;
  ProgressCallback progress;
  std::vector<TraceRow>* trace = nullptr;
};

struct ValidatedRun {
  SolveResult result;
  ValidationReport report;  // ok() always holds for a returned run
  double wall_s = 0.0;
  // The stop flag was raised before the run returned (SIGINT in the CLI): the run was cut short, or
  // started after the request and returned at once. Its figures are not a result.
  bool stop_requested = false;
  nlohmann::json parameters;
};

// The first line of every table and report holding runs the stop flag cut short; their cells are
// marked "[cut short]" and their CSV rows have cut_short = yes.
inline constexpr const char* kCutShortBanner =
    "INTERRUPTED (SIGINT): cells marked [cut short] hold runs stopped early or started after the "
    "interrupt; they are not results.";

// Thrown when a solver returns a solution the validator rejects: a bug, reported with every
// violation.
class InfeasibleSolution : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// What the solver side claims about its solution, for the validator to check.
ClaimedSolution claim_of(const Instance& instance, const Solution& solution);

ValidatedRun run_validated(const Instance& instance, const SolverOptions& options, const RunSpec& spec);

// Makes each named solver once and drops it: throws std::invalid_argument for an unknown name or
// parameters out of range. Experiments call it before their output folder exists, so a typo fails
// at once instead of after hours of runs, and leaves nothing behind.
void check_solvers(const std::vector<std::string>& names, const SolverOptions& options);

}  // namespace uavcover
