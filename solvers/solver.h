#pragma once
// The one interface every solver implements (NN, MMAS, the MIP, the exact DP, MMAS with local
// search). A solver gets an instance, its parameters (fixed at construction), a seed to derive its
// random streams from, a deadline and an optional progress callback; it returns a solution and
// statistics.
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "models/instance.h"
#include "models/random.h"
#include "models/solution.h"
#include "solvers/deadline.h"

namespace uavcover {

// Reported while a solver works; the CLI turns it into a progress line on stderr.
struct Progress {
  long long iteration = 0;
  long long total_iterations = 0;  // 0 when unknown
  Score best_score = 0;
  Distance best_distance = 0.0;
  std::optional<double> bound;  // best upper bound on the score, where the solver has one
  std::string stage;            // what the solver is doing, where it works in stages ("" otherwise)
};
using ProgressCallback = std::function<void(const Progress&)>;

// One row of an iterative solver's convergence trace (the CLI's --trace CSV).
struct TraceRow {
  long long iteration = 0;
  Score iteration_best_score = 0;
  Distance iteration_best_distance = 0.0;
  Score best_score = 0;
  Distance best_distance = 0.0;
  double tau_min = 0.0;
  double tau_max = 0.0;
  // The spread of the trail values after the iteration's update (the paper's MMAS only; NaN
  // otherwise): smallest, median, 90th percentile and largest over the arcs into targets.
  double trail_min = std::numeric_limits<double>::quiet_NaN();
  double trail_median = std::numeric_limits<double>::quiet_NaN();
  double trail_p90 = std::numeric_limits<double>::quiet_NaN();
  double trail_max = std::numeric_limits<double>::quiet_NaN();
};

struct SolveContext {
  Seed seed = 1;  // the run's seed; solvers derive their streams from it (Rng::derive)
  Deadline deadline;
  ProgressCallback progress;  // may be empty
  int threads = 1;
  std::vector<TraceRow>* trace = nullptr;  // when set, iterative solvers append a row per iteration
};

struct SolverStats {
  double time_s = 0.0;
  long long iterations = 0;
  std::optional<double> bound;  // proven upper bound on the score
  bool optimal = false;         // the score is proven optimal
  bool interrupted = false;     // stopped by the deadline or the stop flag
  // Set when the instance's fleet was larger than the number of targets any route could visit:
  // the solver then planned for `fleet_capped_to` UAVs (useful_fleet) instead of `fleet_capped_from`.
  std::optional<int> fleet_capped_from;
  std::optional<int> fleet_capped_to;
  nlohmann::json details = nlohmann::json::object();  // solver-specific figures (nodes, cuts, ...)
};

struct SolveResult {
  Solution solution;
  SolverStats stats;
};

class Solver {
 public:
  virtual ~Solver() = default;
  virtual std::string name() const = 0;
  // The parameters this solver runs with, for output files and logs.
  virtual nlohmann::json parameters() const = 0;
  virtual SolveResult solve(const Instance& instance, SolveContext& context) = 0;
};

}  // namespace uavcover
