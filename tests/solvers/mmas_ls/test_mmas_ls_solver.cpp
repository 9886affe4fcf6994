// The mmas-ls solver as a whole: feasible output, never worse than NN, optimal on tiny instances
// (against a brute-force optimum computed here), deterministic whatever the thread count, and the
// documented edge cases (nothing reachable, parameter errors, stopping at the upper bound).
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <limits>
#include <stdexcept>
#include <vector>

#include "solvers/mmas_ls/mmas_ls_solver.h"
#include "solvers/nn/nn_solver.h"
#include "solvers/registry.h"
#include "tests/solvers/mmas_ls/plans.h"
#include "tests/solvers/mmas_ls/random_instances.h"
#include "validation/validator.h"

namespace uavcover {
namespace {

using uavcover::testing::random_instance;

ValidationReport validate(const Instance& instance, const Solution& solution) {
  ClaimedSolution claimed;
  for (const Route& route : solution.routes) claimed.routes.push_back(route.targets);
  return validate_solution(instance, claimed);
}

SolveResult run(const Instance& instance, const MmasLsParams& params, Seed seed, int threads = 1) {
  return uavcover::testing::solve_mmas_ls(instance, params, seed, threads);
}

// Exact optimum score by brute force: Held-Karp shortest start->subset->end paths, then the best
// packing of up to m disjoint feasible subsets. Only for a handful of targets.
Score brute_force_optimum(const Instance& instance) {
  const int n = instance.num_targets();
  const int subsets = 1 << n;
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> path(static_cast<std::size_t>(subsets * n), inf);  // ends at target j
  for (int j = 0; j < n; ++j) path[static_cast<std::size_t>((1 << j) * n + j)] = instance.distance(0, j + 1);
  for (int set = 1; set < subsets; ++set) {
    for (int j = 0; j < n; ++j) {
      const double here = path[static_cast<std::size_t>(set * n + j)];
      if (!(set & (1 << j)) || here == inf) continue;
      for (int k = 0; k < n; ++k) {
        if (set & (1 << k)) continue;
        auto& next = path[static_cast<std::size_t>((set | (1 << k)) * n + k)];
        next = std::min(next, here + instance.distance(j + 1, k + 1));
      }
    }
  }
  std::vector<Score> single(static_cast<std::size_t>(subsets), -1);  // -1: no feasible route
  single[0] = 0;
  for (int set = 1; set < subsets; ++set) {
    double best = inf;
    for (int j = 0; j < n; ++j) {
      if (set & (1 << j)) {
        best = std::min(best, path[static_cast<std::size_t>(set * n + j)] +
                                  instance.distance(j + 1, instance.end_depot()));
      }
    }
    if (fits_range(best, instance.flight_range())) {
      Score score = 0;
      for (int j = 0; j < n; ++j) {
        if (set & (1 << j)) score += instance.score(j + 1);
      }
      single[static_cast<std::size_t>(set)] = score;
    }
  }
  std::vector<Score> packed = single;  // best score with one route inside each set
  for (int route = 2; route <= instance.uavs(); ++route) {
    std::vector<Score> next = packed;
    for (int set = 1; set < subsets; ++set) {
      for (int sub = set; sub > 0; sub = (sub - 1) & set) {
        const Score one = single[static_cast<std::size_t>(sub)];
        const Score rest = packed[static_cast<std::size_t>(set ^ sub)];
        if (one >= 0 && rest >= 0)
          next[static_cast<std::size_t>(set)] = std::max(next[static_cast<std::size_t>(set)], one + rest);
      }
    }
    packed = next;
  }
  Score best = 0;
  for (Score score : packed) best = std::max(best, score);
  return best;
}

TEST(MmasLsSolver, FeasibleAndNeverWorseThanNearestNeighbour) {
  Rng rng(2024);
  MmasLsParams params;
  params.iterations = 30;
  for (int trial = 0; trial < 12; ++trial) {
    const Instance instance =
        random_instance(rng, 10 + 4 * (trial % 5), 1 + trial % 4, 0.5 + 0.25 * (trial % 4), trial % 3 == 0);
    const SolveResult result = run(instance, params, static_cast<Seed>(trial + 1));
    const ValidationReport report = validate(instance, result.solution);
    ASSERT_TRUE(report.ok()) << report.summary();
    const Objective found = objective(instance, result.solution);
    const Objective nn = objective(instance, nearest_neighbour_routes(instance));
    EXPECT_FALSE(is_better(nn, found)) << "trial " << trial;
    ASSERT_TRUE(result.stats.bound.has_value());
    EXPECT_LE(static_cast<double>(found.score), *result.stats.bound);
  }
}

TEST(MmasLsSolver, FindsTheOptimumOnTinyInstances) {
  Rng rng(77);
  MmasLsParams params;
  params.iterations = 40;
  for (int trial = 0; trial < 10; ++trial) {
    const Instance instance =
        random_instance(rng, 9, 1 + trial % 3, 0.45 + 0.1 * (trial % 3), trial % 2 == 0);
    const SolveResult result = run(instance, params, 3);
    ASSERT_TRUE(validate(instance, result.solution).ok());
    EXPECT_EQ(objective(instance, result.solution).score, brute_force_optimum(instance)) << "trial " << trial;
  }
}

TEST(MmasLsSolver, SameSeedSameResultWhateverTheThreadCount) {
  Rng rng(8);
  MmasLsParams params;
  params.iterations = 25;
  params.stall_iterations = 1000;
  for (int trial = 0; trial < 3; ++trial) {
    const Instance instance = random_instance(rng, 40, 3, 0.6, trial == 1);
    const SolveResult one = run(instance, params, 42, 1);
    const SolveResult two = run(instance, params, 42, 2);
    ASSERT_EQ(one.solution.routes.size(), two.solution.routes.size());
    for (std::size_t r = 0; r < one.solution.routes.size(); ++r) {
      EXPECT_EQ(one.solution.routes[r].targets, two.solution.routes[r].targets);
    }
    EXPECT_EQ(one.stats.iterations, two.stats.iterations);
  }
}

TEST(MmasLsSolver, NothingReachableGivesAnEmptySolution) {
  // The end depot lies beyond the flight range from the start: no route is feasible at all.
  InstanceBuilder builder;
  builder.add_node(0, Point{0, 0}, 0).add_node(1, Point{1, 1}, 5).add_node(2, Point{2, 0}, 3);
  builder.add_node(3, Point{50, 0}, 0).fleet(2, 10.0);
  const Instance instance = builder.build();
  const SolveResult result = run(instance, MmasLsParams{}, 1);
  EXPECT_TRUE(result.solution.routes.empty());
  EXPECT_TRUE(result.stats.optimal);
}

TEST(MmasLsSolver, StopsAtTheUpperBoundAndSaysSo) {
  Rng rng(3);
  const Instance instance = random_instance(rng, 12, 4, 3.0, true);  // every target fits easily
  MmasLsParams params;
  params.iterations = 1000;
  const SolveResult result = run(instance, params, 1);
  EXPECT_EQ(objective(instance, result.solution).score, instance.total_score());
  EXPECT_TRUE(result.stats.optimal);
  EXPECT_LT(result.stats.iterations, 1000);
}

// With 2 UAVs the automatic stall is 9 per reachable target instead of 6 (no decomposition round
// searches inside it); the restart scale is the same for every fleet, and a run that stops on the
// stall stops exactly that many iterations after its best.
TEST(MmasLsSolver, TwoUavRunsStallLongerAtTheSameRestartScale) {
  EXPECT_EQ(default_stall_iterations(98, 2), 882);
  EXPECT_EQ(default_stall_iterations(98, 3), 588);
  EXPECT_EQ(default_stall_iterations(98, 4), 588);
  EXPECT_EQ(default_stall_iterations(98, 1), 588);
  EXPECT_EQ(default_stall_iterations(98, 5), 588);
  EXPECT_EQ(default_stall_iterations(20, 2), 300);
  EXPECT_EQ(default_restart_iterations(98), 147);
  Rng rng(11);
  const Instance instance = random_instance(rng, 50, 2, 1.0, true);  // every target reachable
  MmasLsParams params;
  params.ants = 1;
  params.perturbations = 1;
  const SolveResult result = run(instance, params, 1);
  ASSERT_TRUE(validate(instance, result.solution).ok());
  ASSERT_FALSE(result.stats.optimal);  // stopped by the stall, not at the bound
  const auto& details = result.stats.details;
  const int reachable = details.at("reachable_targets").get<int>();
  EXPECT_GT(reachable, 300 / 9);  // so that 9n, not the floor of 300, is the limit
  EXPECT_EQ(details.at("stall_limit").get<int>(), 9 * reachable);
  EXPECT_EQ(details.at("restart_limit").get<int>(), default_restart_iterations(reachable));
  EXPECT_EQ(result.stats.iterations, details.at("best_iteration").get<long long>() + 9 * reachable);
}

TEST(MmasLsSolver, TraceAndProgressAreReported) {
  Rng rng(4);
  const Instance instance = random_instance(rng, 30, 2, 0.5, false);
  MmasLsParams params;
  params.iterations = 15;
  params.stall_iterations = 1000;
  auto solver = make_mmas_ls_solver(params);
  std::vector<TraceRow> trace;
  int progress_calls = 0;
  SolveContext context;
  context.trace = &trace;
  context.progress = [&](const Progress&) { ++progress_calls; };
  const SolveResult result = solver->solve(instance, context);
  ASSERT_EQ(static_cast<long long>(trace.size()), result.stats.iterations);
  EXPECT_GT(progress_calls, 0);
  for (std::size_t k = 1; k < trace.size(); ++k) {
    // The best never gets worse along the trace, and tau stays within its bounds' order.
    EXPECT_FALSE(is_better(Objective{trace[k - 1].best_score, trace[k - 1].best_distance},
                           Objective{trace[k].best_score, trace[k].best_distance}));
    EXPECT_LE(trace[k].tau_min, trace[k].tau_max);
  }
  EXPECT_EQ(trace.back().best_score, objective(instance, result.solution).score);
}

TEST(MmasLsSolver, ExpiredDeadlineStillReturnsAFeasibleSolution) {
  Rng rng(6);
  const Instance instance = random_instance(rng, 30, 3, 0.7, false);
  auto solver = make_mmas_ls_solver(MmasLsParams{});
  const std::atomic<bool> stop{true};
  SolveContext context;
  context.deadline = Deadline(0.0, &stop);
  const SolveResult result = solver->solve(instance, context);
  EXPECT_TRUE(validate(instance, result.solution).ok());
  EXPECT_FALSE(is_better(objective(instance, nearest_neighbour_routes(instance)),
                         objective(instance, result.solution)));
  EXPECT_EQ(result.stats.iterations, 0);
}

// #18 item 12: the local search itself watches the deadline (on 3 000 nodes one pass outlasted a
// 20 s limit by 36 s). With the stop flag raised before the start, not even the local search on
// the nearest-neighbour start runs: the answer is that start, marked interrupted.
TEST(MmasLsSolver, RaisedStopFlagSkipsEvenTheFirstLocalSearch) {
  Rng rng(12);
  const Instance instance = random_instance(rng, 80, 3, 0.8, true);
  const Solution start = without_empty_routes(nearest_neighbour_routes(instance));
  SolveContext context;
  const std::atomic<bool> stop{true};
  context.deadline = Deadline(0.0, &stop);
  const SolveResult result = make_mmas_ls_solver(MmasLsParams{})->solve(instance, context);
  EXPECT_TRUE(validate(instance, result.solution).ok());
  EXPECT_TRUE(result.stats.interrupted);
  const Solution routes = without_empty_routes(result.solution);
  ASSERT_EQ(routes.routes.size(), start.routes.size());
  for (std::size_t r = 0; r < routes.routes.size(); ++r) EXPECT_EQ(routes.routes[r].targets, start.routes[r].targets);
  // The local search would have improved this start: the test would not show anything otherwise.
  const SolveResult unlimited = run(instance, MmasLsParams{}, 1);
  EXPECT_TRUE(is_better(objective(instance, unlimited.solution), objective(instance, start)));
}

// Wherever a tiny limit stops the run (construction, local search, recombination), the answer is
// feasible and its bound holds.
TEST(MmasLsSolver, TinyLimitsGiveValidAnswersAndBounds) {
  Rng rng(13);
  const Instance instance = random_instance(rng, 150, 4, 0.6, false);
  for (const double limit : {1e-6, 1e-4, 1e-3, 1e-2, 5e-2}) {
    SCOPED_TRACE(limit);
    SolveContext context;
    context.deadline = Deadline(limit);
    const SolveResult result = make_mmas_ls_solver(MmasLsParams{})->solve(instance, context);
    const ValidationReport report = validate(instance, result.solution);
    EXPECT_TRUE(report.ok()) << report.summary();
    ASSERT_TRUE(result.stats.bound.has_value());
    EXPECT_GE(*result.stats.bound, static_cast<double>(report.score));
    EXPECT_TRUE(result.stats.interrupted || result.stats.optimal);
  }
}

TEST(MmasLsParams, RejectsOutOfRangeValuesNamingTheParameter) {
  const auto rejects = [](MmasLsParams params, const std::string& name) {
    try {
      params.validate();
    } catch (const std::invalid_argument& error) {
      EXPECT_NE(std::string(error.what()).find(name), std::string::npos) << error.what();
      return;
    }
    ADD_FAILURE() << name << " accepted";
  };
  MmasLsParams p;
  p.rho = 0.0;
  rejects(p, "rho");
  p = {};
  p.p_best = 1.0;
  rejects(p, "p_best");
  p = {};
  p.ants = 0;
  p.perturbations = 0;
  rejects(p, "ants");
  p = {};
  p.candidates = 0;
  rejects(p, "candidates");
  p = {};
  p.ruin_fraction = 1.5;
  rejects(p, "ruin_fraction");
  p = {};
  p.iterations = -1;
  rejects(p, "iterations");
  EXPECT_NO_THROW(MmasLsParams{}.validate());
  EXPECT_THROW(make_mmas_ls_solver(p), std::invalid_argument);
}

TEST(MmasLsSolver, IsRegistered) {
  SolverOptions options;
  options.mmas_ls.iterations = 3;
  const auto solver = make_solver("mmas-ls", options);
  EXPECT_EQ(solver->name(), "mmas-ls");
  EXPECT_EQ(solver->parameters().at("iterations"), 3);
}

}  // namespace
}  // namespace uavcover
