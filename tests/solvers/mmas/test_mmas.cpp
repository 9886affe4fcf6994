#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "instances/loader.h"
#include "models/instance.h"
#include "models/random.h"
#include "models/solution.h"
#include "solvers/mmas/mmas_colony.h"
#include "solvers/mmas/mmas_solver.h"
#include "solvers/nn/nn_solver.h"
#include "solvers/registry.h"
#include "solvers/working_memory.h"
#include "validation/validator.h"
#include "tests/benchmark_data.h"

namespace uavcover {
namespace {

struct RandomInstanceSpec {
  int targets = 30;
  int uavs = 2;
  double range_factor = 1.0;  // flight range as a multiple of CD
  Seed seed = 1;
  bool unit_scores = true;
  bool closed = true;  // end depot at the start depot
};

// Targets uniformly in a 100 x 100 square, base at its centre (or, for open tours, start and end
// depots on opposite sides as in Chao's sets 1-6).
Instance random_instance(const RandomInstanceSpec& spec) {
  Rng rng(spec.seed);
  InstanceBuilder builder;
  builder.name("random-" + std::to_string(spec.seed));
  builder.add_node(0, spec.closed ? Point{50, 50} : Point{50, 40}, 0);
  for (int k = 1; k <= spec.targets; ++k) {
    const Point where{100.0 * rng.uniform(), 100.0 * rng.uniform()};
    const Score score = spec.unit_scores ? 1 : static_cast<Score>(1 + rng.below(9));
    builder.add_node(k, where, score);
  }
  builder.add_node(spec.closed ? 0 : spec.targets + 1, spec.closed ? Point{50, 50} : Point{50, 60},
                   0);
  builder.closed_tours(spec.closed);
  builder.fleet(1, 1.0);
  const Instance provisional = builder.build();
  return provisional.with_fleet(spec.uavs, spec.range_factor * provisional.critical_distance());
}

MmasParams small_params(int ants = 10, int iterations = 20) {
  MmasParams params;
  params.ants = ants;
  params.iterations = iterations;
  return params;
}

SolveResult run(const Instance& instance, const MmasParams& params, Seed seed = 1, int threads = 1,
                std::vector<TraceRow>* trace = nullptr) {
  auto solver = make_mmas_solver(params);
  SolveContext context;
  context.seed = seed;
  context.threads = threads;
  context.trace = trace;
  return solver->solve(instance, context);
}

// The validator's verdict, with the figures the solver side computes claimed too.
void expect_valid(const Instance& instance, const Solution& solution) {
  ClaimedSolution claimed = claim(solution);
  const SolutionFigures own = figures(instance, solution);
  claimed.covered = own.covered;
  claimed.score = own.score;
  claimed.total_distance = own.total_distance;
  claimed.route_lengths = own.route_lengths;
  const ValidationReport report = validate_solution(instance, claimed);
  EXPECT_TRUE(report.ok()) << report.summary();
}

void expect_not_worse_than_nn(const Instance& instance, const Solution& solution) {
  const Objective nn = objective(instance, nearest_neighbour_routes(instance));
  const Objective found = objective(instance, solution);
  EXPECT_FALSE(is_better(nn, found)) << "NN " << nn.score << "/" << nn.distance << " vs MMAS "
                                     << found.score << "/" << found.distance;
}

std::vector<std::vector<NodeIndex>> routes_of(const Solution& solution) {
  std::vector<std::vector<NodeIndex>> routes;
  for (const Route& route : solution.routes) routes.push_back(route.targets);
  return routes;
}

// ----- parameters -------------------------------------------------------------------------------

std::string rejection(const MmasParams& params) {
  try {
    params.validate();
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "";
}

TEST(MmasParams, DefaultsArePaperTable2AndValid) {
  const MmasParams params;
  EXPECT_NO_THROW(params.validate());
  const nlohmann::json json = params.to_json();
  EXPECT_EQ(json.at("ants"), 151);
  EXPECT_EQ(json.at("iterations"), 1000);
  EXPECT_DOUBLE_EQ(json.at("rho").get<double>(), 0.01);
  EXPECT_DOUBLE_EQ(json.at("beta").get<double>(), 7.0);
  EXPECT_DOUBLE_EQ(json.at("alpha").get<double>(), 1.0);
  EXPECT_EQ(json.at("pheromone_update"), "iteration-best");
  EXPECT_EQ(json.at("tau_min_schedule"), "total");
  EXPECT_EQ(json.at("tau_max_rule"), "initial");
  EXPECT_EQ(json.at("trails"), "symmetric");
  EXPECT_EQ(json.at("heuristic"), "score-per-distance");
}

TEST(MmasParams, OutOfRangeValuesAreRejectedNamingTheOption) {
  const auto with = [](auto change) {
    MmasParams params;
    change(params);
    return rejection(params);
  };
  EXPECT_EQ(with([](MmasParams& p) { p.rho = 1.5; }), "--rho must be in (0, 1), got 1.5");
  EXPECT_NE(with([](MmasParams& p) { p.rho = 0.0; }).find("--rho"), std::string::npos);
  EXPECT_NE(with([](MmasParams& p) { p.rho = 1.0; }).find("--rho"), std::string::npos);
  EXPECT_NE(with([](MmasParams& p) { p.rho = std::nan(""); }).find("--rho"), std::string::npos);
  EXPECT_NE(with([](MmasParams& p) { p.ants = 0; }).find("--ants"), std::string::npos);
  EXPECT_NE(with([](MmasParams& p) { p.ants = -3; }).find("--ants"), std::string::npos);
  EXPECT_NE(with([](MmasParams& p) { p.iterations = 0; }).find("--iterations"), std::string::npos);
  EXPECT_NE(with([](MmasParams& p) { p.beta = -0.5; }).find("--beta"), std::string::npos);
  EXPECT_NE(with([](MmasParams& p) { p.beta = std::nan(""); }).find("--beta"), std::string::npos);
  EXPECT_NE(with([](MmasParams& p) { p.alpha = -1.0; }).find("--alpha"), std::string::npos);
  EXPECT_NE(with([](MmasParams& p) { p.alpha = std::nan(""); }).find("--alpha"), std::string::npos);
  EXPECT_NE(with([](MmasParams& p) { p.cost_floor = 0.0; }).find("--cost-floor"),
            std::string::npos);
  EXPECT_NE(with([](MmasParams& p) { p.cost_floor = 2.0; }).find("--cost-floor"),
            std::string::npos);
  EXPECT_EQ(with([](MmasParams& p) {
              p.alpha = 0.0;
              p.beta = 0.0;
            }),
            "");  // zero exponents are fine

  MmasParams bad;
  bad.rho = -0.1;
  EXPECT_THROW(make_mmas_solver(bad), std::invalid_argument);
  SolverOptions options;
  options.mmas.ants = 0;
  EXPECT_THROW(make_solver("mmas", options), std::invalid_argument);
}

TEST(MmasParams, OptionNamesRoundTripAndUnknownNamesAreRejected) {
  for (const auto& name : mmas_pheromone_update_names())
    EXPECT_EQ(to_string(parse_mmas_pheromone_update(name)), name);
  for (const auto& name : mmas_tau_min_schedule_names())
    EXPECT_EQ(to_string(parse_mmas_tau_min_schedule(name)), name);
  for (const auto& name : mmas_tau_max_rule_names())
    EXPECT_EQ(to_string(parse_mmas_tau_max_rule(name)), name);
  for (const auto& name : mmas_trails_names()) EXPECT_EQ(to_string(parse_mmas_trails(name)), name);
  for (const auto& name : mmas_heuristic_names())
    EXPECT_EQ(to_string(parse_mmas_heuristic(name)), name);
  EXPECT_EQ(mmas_trails_names().size(), 2U);
  try {
    parse_mmas_trails("both");
    ADD_FAILURE() << "accepted 'both'";
  } catch (const std::invalid_argument& error) {
    EXPECT_EQ(std::string(error.what()), "--trails must be one of symmetric, directed; got 'both'");
  }
  EXPECT_THROW(parse_mmas_pheromone_update(""), std::invalid_argument);
  EXPECT_THROW(parse_mmas_tau_min_schedule("Total"), std::invalid_argument);
  EXPECT_THROW(parse_mmas_tau_max_rule("max"), std::invalid_argument);
  EXPECT_THROW(parse_mmas_heuristic("score"), std::invalid_argument);
}

TEST(MmasSolver, IsRegisteredAndReportsItsParameters) {
  SolverOptions options;
  options.mmas.ants = 7;
  const auto solver = make_solver("mmas", options);
  EXPECT_EQ(solver->name(), "mmas");
  EXPECT_EQ(solver->parameters().at("ants"), 7);
}

// ----- solutions --------------------------------------------------------------------------------

TEST(MmasSolver, SolutionsAreValidAndNeverWorseThanNn) {
  int improved = 0;
  for (Seed seed = 1; seed <= 6; ++seed) {
    const Instance instance = random_instance({.targets = 25 + 5 * static_cast<int>(seed),
                                               .uavs = 1 + static_cast<int>(seed % 3),
                                               .range_factor = 0.8 + 0.2 * static_cast<double>(seed % 3),
                                               .seed = seed});
    const SolveResult result = run(instance, small_params(15, 25), seed);
    expect_valid(instance, result.solution);
    expect_not_worse_than_nn(instance, result.solution);
    EXPECT_EQ(result.stats.iterations, 25);
    EXPECT_FALSE(result.stats.interrupted);
    const Objective nn = objective(instance, nearest_neighbour_routes(instance));
    if (is_better(objective(instance, result.solution), nn)) ++improved;
  }
  // The colony is meant to beat the greedy start; on these instances it does most of the time.
  EXPECT_GE(improved, 3);
}

TEST(MmasSolver, GeneralTopWithOpenToursAndScores) {
  for (Seed seed = 11; seed <= 13; ++seed) {
    const Instance instance = random_instance(
        {.targets = 40, .uavs = 3, .range_factor = 0.7, .seed = seed, .unit_scores = false, .closed = false});
    ASSERT_FALSE(instance.closed_tours());
    ASSERT_FALSE(instance.unit_scores());
    for (const MmasHeuristic heuristic :
         {MmasHeuristic::score_per_distance, MmasHeuristic::distance}) {
      MmasParams params = small_params(12, 20);
      params.heuristic = heuristic;
      const SolveResult result = run(instance, params, seed);
      expect_valid(instance, result.solution);
      expect_not_worse_than_nn(instance, result.solution);
    }
  }
}

TEST(MmasSolver, ZeroScoreTargetsAreNeverVisited) {
  InstanceBuilder builder;
  builder.add_node(0, {0, 0}, 0);
  builder.add_node(1, {1, 0}, 0)
      .add_node(2, {2, 0}, 5)
      .add_node(3, {0, 1}, 0)
      .add_node(4, {0, 2}, 3);
  builder.add_node(0, {0, 0}, 0).fleet(2, 10.0);
  const Instance instance = builder.build();
  const SolveResult result = run(instance, small_params(5, 5));
  expect_valid(instance, result.solution);
  EXPECT_EQ(objective(instance, result.solution).score, 8);
  for (const Route& route : result.solution.routes) {
    for (const NodeIndex target : route.targets) EXPECT_GT(instance.score(target), 0);
  }
}

TEST(MmasSolver, EveryOptionCombinationGivesValidSolutions) {
  const Instance instance = random_instance({.targets = 35, .uavs = 2, .range_factor = 0.9, .seed = 21});
  for (const auto update : {MmasPheromoneUpdate::iteration_best, MmasPheromoneUpdate::every_ant}) {
    for (const auto schedule : {MmasTauMinSchedule::total, MmasTauMinSchedule::current}) {
      for (const auto rule : {MmasTauMaxRule::initial, MmasTauMaxRule::best}) {
        for (const auto trails : {MmasTrails::symmetric, MmasTrails::directed}) {
          MmasParams params = small_params(6, 8);
          params.pheromone_update = update;
          params.tau_min_schedule = schedule;
          params.tau_max_rule = rule;
          params.trails = trails;
          params.alpha = 2.0;  // also exercises the pow path of the weight refresh
          std::vector<TraceRow> trace;
          const SolveResult result = run(instance, params, 3, 2, &trace);
          expect_valid(instance, result.solution);
          expect_not_worse_than_nn(instance, result.solution);
          ASSERT_EQ(trace.size(), 8U);
          for (const TraceRow& row : trace) {
            EXPECT_TRUE(std::isfinite(row.tau_max));
            EXPECT_GT(row.tau_min, 0.0);
            EXPECT_LE(row.tau_min, row.tau_max);
          }
        }
      }
    }
  }
}

TEST(MmasSolver, ExtremeExponentsStayValid) {
  const Instance instance = random_instance({.targets = 30, .seed = 5});
  for (const double beta : {0.0, 60.0, 400.0}) {  // 400 drives every weight to 0 or infinity
    MmasParams params = small_params(5, 5);
    params.beta = beta;
    const SolveResult result = run(instance, params);
    expect_valid(instance, result.solution);
    expect_not_worse_than_nn(instance, result.solution);
  }
}

TEST(MmasSolver, SameSeedSameRoutesForEveryThreadCount) {
  const Instance instance = random_instance({.targets = 60, .uavs = 3, .range_factor = 0.8, .seed = 7});
  const MmasParams params = small_params(13, 15);
  std::vector<TraceRow> trace_one;
  const SolveResult one = run(instance, params, 99, 1, &trace_one);
  for (const int threads : {2, 3, 16}) {
    std::vector<TraceRow> trace;
    const SolveResult many = run(instance, params, 99, threads, &trace);
    EXPECT_EQ(routes_of(many.solution), routes_of(one.solution)) << threads << " threads";
    ASSERT_EQ(trace.size(), trace_one.size());
    for (std::size_t k = 0; k < trace.size(); ++k) {
      EXPECT_EQ(trace[k].iteration_best_score, trace_one[k].iteration_best_score);
      EXPECT_EQ(trace[k].iteration_best_distance, trace_one[k].iteration_best_distance);
    }
  }
  // And the same again on a second run with the same seed.
  EXPECT_EQ(routes_of(run(instance, params, 99, 2).solution), routes_of(one.solution));
}

TEST(MmasSolver, EveryAntUpdateIsDeterministicToo) {
  const Instance instance = random_instance({.targets = 40, .uavs = 2, .range_factor = 0.8, .seed = 17});
  MmasParams params = small_params(6, 6);
  params.pheromone_update = MmasPheromoneUpdate::every_ant;
  const SolveResult one = run(instance, params, 5, 1);
  const SolveResult two = run(instance, params, 5, 2);
  EXPECT_EQ(routes_of(two.solution), routes_of(one.solution));
  EXPECT_EQ(two.stats.details.at("threads"), 1);  // the ants depend on each other
}

TEST(MmasSolver, ScoreAwareHeuristicIsThePapersForUnitScores) {
  const Instance instance = random_instance({.targets = 40, .uavs = 2, .range_factor = 0.8, .seed = 18});
  MmasParams paper = small_params(8, 10);
  paper.heuristic = MmasHeuristic::distance;
  MmasParams score_aware = paper;
  score_aware.heuristic = MmasHeuristic::score_per_distance;
  EXPECT_EQ(routes_of(run(instance, score_aware, 6).solution),
            routes_of(run(instance, paper, 6).solution));
}

TEST(MmasSolver, DifferentSeedsUsuallyDiffer) {
  const Instance instance = random_instance({.targets = 50, .uavs = 2, .range_factor = 0.8, .seed = 8});
  std::set<std::vector<std::vector<NodeIndex>>> distinct;
  for (Seed seed = 1; seed <= 5; ++seed)
    distinct.insert(routes_of(run(instance, small_params(4, 3), seed).solution));
  EXPECT_GE(distinct.size(), 2U);
}

TEST(MmasSolver, ExpiredDeadlineReturnsTheNnStart) {
  const Instance instance = random_instance({.targets = 40, .seed = 9});
  const std::atomic<bool> stop{true};
  auto solver = make_mmas_solver(small_params());
  SolveContext context;
  context.deadline = Deadline(0.0, &stop);
  const SolveResult result = solver->solve(instance, context);
  expect_valid(instance, result.solution);
  expect_not_worse_than_nn(instance, result.solution);
  EXPECT_TRUE(result.stats.interrupted);
  EXPECT_EQ(result.stats.iterations, 0);
}

TEST(MmasSolver, StopsAtTheIterationWhereTheDeadlineExpires) {
  const Instance instance = random_instance({.targets = 40, .seed = 10});
  std::atomic<bool> stop{false};
  std::vector<long long> reported;
  auto solver = make_mmas_solver(small_params(5, 50));
  SolveContext context;
  context.deadline = Deadline(0.0, &stop);
  context.progress = [&](const Progress& progress) {
    reported.push_back(progress.iteration);
    EXPECT_EQ(progress.total_iterations, 50);
    if (progress.iteration == 4) stop = true;
  };
  const SolveResult result = solver->solve(instance, context);
  expect_valid(instance, result.solution);
  EXPECT_TRUE(result.stats.interrupted);
  EXPECT_EQ(result.stats.iterations, 4);
  EXPECT_EQ(reported, (std::vector<long long>{1, 2, 3, 4}));
}

TEST(MmasSolver, TraceFollowsTheRun) {
  const Instance instance = random_instance({.targets = 45, .uavs = 2, .range_factor = 0.8, .seed = 12});
  std::vector<TraceRow> trace;
  const SolveResult result = run(instance, small_params(8, 30), 4, 1, &trace);
  ASSERT_EQ(trace.size(), 30U);
  const Objective nn = objective(instance, nearest_neighbour_routes(instance));
  Objective previous = nn;
  for (std::size_t k = 0; k < trace.size(); ++k) {
    EXPECT_EQ(trace[k].iteration, static_cast<long long>(k + 1));
    const Objective best{trace[k].best_score, trace[k].best_distance};
    EXPECT_FALSE(is_better(previous, best));  // the best so far never gets worse
    EXPECT_FALSE(
        is_better({trace[k].iteration_best_score, trace[k].iteration_best_distance}, best));
    EXPECT_DOUBLE_EQ(trace[k].tau_min, trace.front().tau_min);  // fixed under the defaults
    previous = best;
  }
  const Objective final_objective = objective(instance, result.solution);
  EXPECT_EQ(final_objective.score, trace.back().best_score);
  EXPECT_NEAR(final_objective.distance, trace.back().best_distance, 1e-6);
  // Eq. 6 with the defaults: tau_min = (1 - rho)^(iterations / 10) * tau_max.
  EXPECT_NEAR(trace.back().tau_min, std::pow(0.99, 3.0) * trace.back().tau_max,
              1e-9 * trace.back().tau_max);
}

// ----- readings of Eq. 6 and Eq. 8 (docs/mmas.md) ------------------------------------------------

std::vector<double> tau_mins_of(const std::vector<TraceRow>& trace) {
  std::vector<double> values;
  for (const TraceRow& row : trace) values.push_back(row.tau_min);
  return values;
}

TEST(MmasSolver, TauMinByUpdatesFallsOncePerAntUnderEveryAntUpdates) {
  const Instance instance = random_instance({.targets = 40, .uavs = 2, .range_factor = 0.8, .seed = 31});
  MmasParams params = small_params(7, 6);
  params.pheromone_update = MmasPheromoneUpdate::every_ant;
  params.tau_min_schedule = MmasTauMinSchedule::updates;
  std::vector<TraceRow> trace;
  const SolveResult result = run(instance, params, 2, 1, &trace);
  ASSERT_EQ(trace.size(), 6U);
  EXPECT_EQ(result.stats.details.at("pheromone_updates"), 6 * 7);
  for (const TraceRow& row : trace) {
    // After iteration t, t * ants updates are done: tau_min = (1 - rho)^(t * ants / 10) * tau_max.
    const double expected = std::pow(1.0 - params.rho, static_cast<double>(row.iteration) * 7 / 10.0) * row.tau_max;
    EXPECT_NEAR(row.tau_min, expected, 1e-12 * row.tau_max) << "iteration " << row.iteration;
  }
  // Under the iteration count (current) tau_min falls once per iteration only: a higher floor.
  MmasParams by_iteration = params;
  by_iteration.tau_min_schedule = MmasTauMinSchedule::current;
  std::vector<TraceRow> slower;
  run(instance, by_iteration, 2, 1, &slower);
  EXPECT_NEAR(slower.back().tau_min, std::pow(1.0 - params.rho, 0.6) * slower.back().tau_max,
              1e-12 * slower.back().tau_max);
  EXPECT_GT(slower.back().tau_min, trace.back().tau_min);
  expect_valid(instance, result.solution);
}

TEST(MmasSolver, TauMinByUpdatesIsTheIterationCountWithOneUpdatePerIteration) {
  // With the defaults' one update per iteration, the update count is the iteration number.
  const Instance instance = random_instance({.targets = 40, .uavs = 2, .range_factor = 0.8, .seed = 32});
  MmasParams updates = small_params(8, 10);
  updates.tau_min_schedule = MmasTauMinSchedule::updates;
  MmasParams current = updates;
  current.tau_min_schedule = MmasTauMinSchedule::current;
  std::vector<TraceRow> by_updates, by_iteration;
  const SolveResult a = run(instance, updates, 3, 1, &by_updates);
  const SolveResult b = run(instance, current, 3, 1, &by_iteration);
  EXPECT_EQ(routes_of(a.solution), routes_of(b.solution));
  EXPECT_EQ(tau_mins_of(by_updates), tau_mins_of(by_iteration));
}

TEST(MmasSolver, EachDepositReadingChangesTheRunAndIsDeterministicForEveryThreadCount) {
  const Instance instance = random_instance({.targets = 60, .uavs = 3, .range_factor = 0.8, .seed = 33});
  // Fast evaporation and a weak heuristic, so that the trails steer the ants (with Table 2's
  // rho = 0.01 and beta = 7 they hardly do, see docs/reproduction.md).
  MmasParams base = small_params(12, 25);
  base.rho = 0.3;
  base.beta = 1.0;
  std::vector<TraceRow> default_trace;
  run(instance, base, 4, 1, &default_trace);
  for (const auto deposit : {MmasDeposit::own_route, MmasDeposit::all_ants}) {
    MmasParams params = base;
    params.deposit = deposit;
    std::vector<TraceRow> one;
    const SolveResult first = run(instance, params, 4, 1, &one);
    expect_valid(instance, first.solution);
    expect_not_worse_than_nn(instance, first.solution);
    // Several depositors per iteration: own-route is one update per ant, all-ants one in all.
    EXPECT_EQ(first.stats.details.at("pheromone_updates"),
              deposit == MmasDeposit::own_route ? 25 * 12 : 25);
    // The trails differ from the iteration-best deposit's, so the ants of later iterations do.
    bool trails_differ = false;
    bool ants_differ = false;
    for (std::size_t k = 0; k < one.size(); ++k) {
      trails_differ = trails_differ || one[k].trail_median != default_trace[k].trail_median ||
                      one[k].trail_p90 != default_trace[k].trail_p90;
      ants_differ = ants_differ || one[k].iteration_best_score != default_trace[k].iteration_best_score ||
                    one[k].iteration_best_distance != default_trace[k].iteration_best_distance;
    }
    EXPECT_TRUE(trails_differ) << to_string(deposit);
    EXPECT_TRUE(ants_differ) << to_string(deposit);
    for (const int threads : {2, 3}) {
      std::vector<TraceRow> many;
      const SolveResult again = run(instance, params, 4, threads, &many);
      EXPECT_EQ(routes_of(again.solution), routes_of(first.solution)) << to_string(deposit) << ", " << threads;
      ASSERT_EQ(many.size(), one.size());
      for (std::size_t k = 0; k < many.size(); ++k) {
        EXPECT_EQ(many[k].iteration_best_score, one[k].iteration_best_score);
        EXPECT_EQ(many[k].iteration_best_distance, one[k].iteration_best_distance);
      }
    }
  }
}

TEST(MmasSolver, OwnRouteUnderEveryAntUpdatesDepositsTheAntJustBuilt) {
  const Instance instance = random_instance({.targets = 40, .uavs = 2, .range_factor = 0.8, .seed = 34});
  MmasParams best_so_far = small_params(6, 12);
  best_so_far.rho = 0.3;
  best_so_far.beta = 1.0;
  best_so_far.pheromone_update = MmasPheromoneUpdate::every_ant;
  MmasParams own = best_so_far;
  own.deposit = MmasDeposit::own_route;
  std::vector<TraceRow> a, b;
  const SolveResult own_result = run(instance, own, 5, 1, &a);
  run(instance, best_so_far, 5, 1, &b);
  expect_valid(instance, own_result.solution);
  bool differs = false;
  for (std::size_t k = 0; k < a.size(); ++k) {
    differs = differs || a[k].iteration_best_distance != b[k].iteration_best_distance ||
              a[k].trail_median != b[k].trail_median;
  }
  EXPECT_TRUE(differs);
  EXPECT_EQ(routes_of(run(instance, own, 5, 2).solution), routes_of(own_result.solution));
}

TEST(MmasSolver, EveryDepositScheduleAndUpdateGivesValidSolutionsWithinTheTrailLimits) {
  const Instance instance = random_instance({.targets = 35, .uavs = 2, .range_factor = 0.9, .seed = 35});
  for (const auto deposit : {MmasDeposit::iteration_best, MmasDeposit::own_route, MmasDeposit::all_ants}) {
    for (const auto update : {MmasPheromoneUpdate::iteration_best, MmasPheromoneUpdate::every_ant}) {
      if (deposit == MmasDeposit::all_ants && update == MmasPheromoneUpdate::every_ant) continue;  // rejected
      for (const auto schedule : {MmasTauMinSchedule::total, MmasTauMinSchedule::current, MmasTauMinSchedule::updates}) {
        MmasParams params = small_params(6, 8);
        params.deposit = deposit;
        params.pheromone_update = update;
        params.tau_min_schedule = schedule;
        std::vector<TraceRow> trace;
        const SolveResult result = run(instance, params, 3, 2, &trace);
        expect_valid(instance, result.solution);
        expect_not_worse_than_nn(instance, result.solution);
        for (const TraceRow& row : trace) {
          EXPECT_GT(row.tau_min, 0.0);
          EXPECT_LE(row.tau_min, row.tau_max);
          // The trace's trail spread lies within the limits of the update just done.
          EXPECT_GE(row.trail_min, row.tau_min * (1 - 1e-12));
          EXPECT_LE(row.trail_min, row.trail_median);
          EXPECT_LE(row.trail_median, row.trail_p90);
          EXPECT_LE(row.trail_p90, row.trail_max);
          EXPECT_LE(row.trail_max, row.tau_max * (1 + 1e-12));
        }
        // Some trail has been strengthened above the evaporated rest.
        EXPECT_GT(trace.back().trail_max, trace.back().trail_min);
      }
    }
  }
}

TEST(MmasParams, AllAntsDepositNeedsOneUpdatePerIteration) {
  MmasParams params;
  params.deposit = MmasDeposit::all_ants;
  EXPECT_NO_THROW(params.validate());
  params.pheromone_update = MmasPheromoneUpdate::every_ant;
  EXPECT_NE(rejection(params).find("--deposit all-ants"), std::string::npos) << rejection(params);
  EXPECT_EQ(parse_mmas_deposit("own-route"), MmasDeposit::own_route);
  EXPECT_EQ(to_string(MmasDeposit::all_ants), "all-ants");
  EXPECT_THROW(parse_mmas_deposit("best"), std::invalid_argument);
  EXPECT_EQ(parse_mmas_tau_min_schedule("updates"), MmasTauMinSchedule::updates);
  EXPECT_EQ(MmasParams{}.to_json().at("deposit"), "iteration-best");
  for (const auto& name : mmas_deposit_names()) EXPECT_EQ(to_string(parse_mmas_deposit(name)), name);
}

TEST(MmasSolver, FullCoverageKeepsTrailsFinite) {
  // A range so large that NN already covers everything: c = 0 in Eq. 5.
  const Instance instance = random_instance({.targets = 30, .uavs = 2, .range_factor = 1000.0, .seed = 13});
  ASSERT_EQ(objective(instance, nearest_neighbour_routes(instance)).score, 30);
  for (const auto rule : {MmasTauMaxRule::initial, MmasTauMaxRule::best}) {
    MmasParams params = small_params(8, 15);
    params.tau_max_rule = rule;
    std::vector<TraceRow> trace;
    const SolveResult result = run(instance, params, 2, 1, &trace);
    expect_valid(instance, result.solution);
    expect_not_worse_than_nn(instance, result.solution);
    EXPECT_EQ(objective(instance, result.solution).score, 30);
    for (const TraceRow& row : trace) {
      EXPECT_TRUE(std::isfinite(row.tau_max));
      EXPECT_TRUE(std::isfinite(row.tau_min));
      EXPECT_GT(row.tau_min, 0.0);
    }
    // The floor: c = 0.5 / 30, so tau_max = 1 / (0.01 * c) = 6000.
    EXPECT_NEAR(result.stats.details.at("tau_max").get<double>(), 6000.0, 1e-6);
  }
  MmasParams params = small_params(4, 4);
  params.cost_floor = 1.0;  // a whole target's worth: tau_max = 1 / (0.01 / 30) = 3000
  EXPECT_NEAR(run(instance, params).stats.details.at("tau_max").get<double>(), 3000.0, 1e-6);
}

TEST(MmasSolver, DegenerateInstances) {
  {  // no targets at all
    InstanceBuilder builder;
    builder.add_node(0, {0, 0}, 0).add_node(0, {0, 0}, 0).fleet(2, 1.0);
    const Instance instance = builder.build();
    const SolveResult result = run(instance, small_params());
    EXPECT_TRUE(result.solution.routes.empty());
  }
  {  // no target within range
    InstanceBuilder builder;
    builder.add_node(0, {0, 0}, 0).add_node(1, {10, 0}, 1).add_node(0, {0, 0}, 0).fleet(2, 5.0);
    const Instance instance = builder.build();
    const SolveResult result = run(instance, small_params());
    EXPECT_TRUE(result.solution.routes.empty());
    expect_valid(instance, result.solution);
  }
  {  // coincident targets (d = 0) and a target on the base
    InstanceBuilder builder;
    builder.add_node(0, {0, 0}, 0)
        .add_node(1, {3, 0}, 1)
        .add_node(2, {3, 0}, 1)
        .add_node(3, {0, 0}, 1);
    builder.add_node(4, {0, 4}, 1).add_node(0, {0, 0}, 0).fleet(1, 6.0);
    const Instance instance = builder.build();
    std::vector<TraceRow> trace;
    const SolveResult result = run(instance, small_params(5, 5), 1, 1, &trace);
    expect_valid(instance, result.solution);
    EXPECT_EQ(objective(instance, result.solution).score, 3);
    for (const TraceRow& row : trace) EXPECT_TRUE(std::isfinite(row.tau_max));
  }
}

// ----- the colony -------------------------------------------------------------------------------

TEST(MmasColony, AntsBuildFeasibleSolutionsWithTheirClaimedFigures) {
  const Instance instance = random_instance(
      {.targets = 40, .uavs = 3, .range_factor = 0.7, .seed = 14, .unit_scores = false, .closed = false});
  const MmasColony colony(instance, MmasParams{});
  AntScratch scratch = colony.make_scratch();
  AntSolution ant;
  for (std::uint64_t k = 0; k < 50; ++k) {
    Rng rng = Rng::derive(5, 0, k);
    colony.construct(rng, scratch, ant);
    const Solution solution = ant.to_solution();
    expect_valid(instance, solution);
    const SolutionFigures own = figures(instance, solution);
    EXPECT_EQ(ant.score, own.score);
    EXPECT_NEAR(ant.distance, own.total_distance, 1e-9 * own.total_distance);
    EXPECT_LE(ant.num_routes(), instance.uavs());
  }
}

MmasParams trail_test_params(MmasTrails trails) {
  MmasParams params;
  params.trails = trails;
  params.rho = 0.2;
  return params;
}

// Sets every trail to 10 and builds one ant (seed 3).
AntSolution ant_on_trails_of_ten(MmasColony& colony) {
  colony.fill_trails(10.0);
  AntScratch scratch = colony.make_scratch();
  AntSolution ant;
  Rng rng(3);
  colony.construct(rng, scratch, ant);
  return ant;
}

TEST(MmasColony, TrailsStayWithinTheirLimits) {
  const Instance instance = random_instance({.targets = 20, .seed = 15});
  for (const auto trails : {MmasTrails::symmetric, MmasTrails::directed}) {
    MmasColony colony(instance, trail_test_params(trails));
    const AntSolution ant = ant_on_trails_of_ten(colony);
    ASSERT_GE(ant.targets.size(), 2U);
    const NodeIndex first = ant.targets[0];
    const NodeIndex second = ant.targets[1];
    colony.update_trails(ant, 1.0, 2.0, 10.0);
    EXPECT_DOUBLE_EQ(colony.trail(first, second), 8.0 + 1.0);  // Eq. 7 then Eq. 8
    // The first route's return leg: on a closed tour, symmetric trails put it on the edge between
    // the base and the last target; directed trails on the arc into the end depot.
    const NodeIndex last = ant.targets[static_cast<std::size_t>(ant.route_ends[0] - 1)];
    ASSERT_NE(last, first);
    if (trails == MmasTrails::symmetric) {
      EXPECT_DOUBLE_EQ(colony.trail(second, first), 9.0);
      EXPECT_DOUBLE_EQ(colony.trail(Instance::start_depot(), last), 9.0);
      EXPECT_DOUBLE_EQ(colony.trail(last, Instance::start_depot()), 9.0);
    } else {
      EXPECT_DOUBLE_EQ(colony.trail(second, first), 8.0);
      EXPECT_DOUBLE_EQ(colony.trail(Instance::start_depot(), last), 8.0);
      EXPECT_DOUBLE_EQ(colony.trail(last, instance.end_depot()), 9.0);
    }
    for (int round = 0; round < 40; ++round) colony.update_trails(ant, 5.0, 2.0, 10.0);
    EXPECT_DOUBLE_EQ(colony.max_trail(), 10.0);  // the deposits hit tau_max ...
    EXPECT_DOUBLE_EQ(colony.min_trail(), 2.0);   // ... and evaporation tau_min
    EXPECT_DOUBLE_EQ(colony.trail(first, second), 10.0);
  }
}

TEST(MmasColony, CostIsEquationFiveWithAFloor) {
  const Instance instance = random_instance({.targets = 20, .seed = 16});
  const MmasColony colony(instance, MmasParams{});
  EXPECT_DOUBLE_EQ(colony.cost(0), 1.0);
  EXPECT_DOUBLE_EQ(colony.cost(5), 0.75);
  EXPECT_DOUBLE_EQ(colony.cost(20), 0.5 / 20.0);
}

// ----- the paper's instance ---------------------------------------------------------------------

// The paper's instance and fleet; needs ch150.tsp on the data search path (docs/data.md).
Instance paper_instance() {
  LoadOptions options;
  options.uavs = 5;
  options.range = std::string("CD");
  return load_instance("ch150", options);
}

TEST(MmasSolver, Ch150AtTheCriticalDistance) {
  UAVCOVER_NEED_INSTANCE("ch150");
  const Instance instance = paper_instance();
  ASSERT_EQ(instance.num_targets(), 149);
  const SolveResult result = run(instance, small_params(20, 30), 1, 2);
  expect_valid(instance, result.solution);
  const Objective nn = objective(instance, nearest_neighbour_routes(instance));
  EXPECT_GT(objective(instance, result.solution).score, nn.score);
}

// ----- above the switch: trails on candidate arcs ------------------------------------------------

// A generated uniform instance (integer coordinates in [0, 1000]^2, so a few coincident targets)
// with `targets` targets, as `uavcover solve gen:uniform:N:SEED` loads it.
Instance generated_instance(int targets, int uavs, const std::string& range) {
  LoadOptions options;
  options.uavs = uavs;
  options.range = range;
  return load_instance("gen:uniform:" + std::to_string(targets) + ":1", options);
}

// N targets on a line, unit scores; cheap to build at any size (distances on demand).
Instance line_instance(int targets) {
  InstanceBuilder builder;
  for (int k = 0; k < targets + 2; ++k)
    builder.add_node(k, {static_cast<double>(k), 0}, k == 0 || k == targets + 1 ? 0 : 1);
  return builder.fleet(1, 100.0).build();
}

// docs/mmas.md: the paper's full scan up to 5 000 targets, candidate arcs from 5 001 on.
TEST(MmasColony, SwitchesToCandidateArcsAboveFiveThousandTargets) {
  EXPECT_EQ(kMmasFullScanMaxTargets, 5000);
  EXPECT_FALSE(mmas_candidate_restricted(line_instance(5000)));
  EXPECT_TRUE(mmas_candidate_restricted(line_instance(5001)));
  // The paper's instances are far below it.
  EXPECT_FALSE(mmas_candidate_restricted(random_instance({.targets = 149})));
  const Instance above = generated_instance(5001, 3, "0.3CD");
  const MmasColony colony(above, MmasParams{});
  ASSERT_TRUE(colony.candidate_restricted());
  // The start depot's row (every target an ant may visit) plus at most 20 arcs per such target.
  const std::size_t reachable = colony.construction_targets().size();
  EXPECT_GT(colony.trail_arcs(), reachable);
  EXPECT_LE(colony.trail_arcs(), reachable * (kMmasCandidateArcs + 1));
}

// The memory estimate comes before any allocation: the full scan's five tables are 1 GB at the
// switch, the candidate arcs about 1 KB per node, so mmas refuses only from about 4.8 million
// nodes on (with the limit and what to use instead).
TEST(MmasColony, EstimatesItsTablesBeforeAllocating) {
  EXPECT_NEAR(colony_memory_bytes(line_instance(5000)), 5.0 * 8.0 * 5002.0 * 5002.0, 1.0);
  const double above = colony_memory_bytes(line_instance(5001));
  EXPECT_LT(above, 5003.0 * 1200.0);
  EXPECT_GT(above, 5003.0 * 21.0 * 44.0);
  EXPECT_NO_THROW(check_colony_memory(line_instance(11000)));  // refused by the dense tables before
  EXPECT_LT(colony_memory_bytes(line_instance(100000)), 0.15e9);
  // A colony of 4.9 million nodes would need more than the limit (tested on the estimate alone: the
  // instance would take a second to build).
  EXPECT_GT(colony_memory_bytes(line_instance(100000)) / 100002.0 * 4.9e6, kWorkingMemoryLimitBytes);
}

TEST(MmasColony, CandidateTrailsLiveOnCandidateArcsOnly) {
  const Instance instance = generated_instance(5001, 3, "0.3CD");
  for (const auto trails : {MmasTrails::symmetric, MmasTrails::directed}) {
    MmasColony colony(instance, trail_test_params(trails));
    const AntSolution ant = ant_on_trails_of_ten(colony);
    expect_valid(instance, ant.to_solution());
    ASSERT_GE(ant.targets.size(), 2U);
    const NodeIndex first = ant.targets[0];
    colony.update_trails(ant, 1.0, 2.0, 10.0);
    // The first leg leaves the start depot, whose row holds every target.
    EXPECT_DOUBLE_EQ(colony.trail(Instance::start_depot(), first), 8.0 + 1.0);
    // From a target, only its (at most 20) candidate arcs carry a trail.
    int with_trail = 0;
    for (NodeIndex to = instance.first_target(); to <= instance.last_target(); ++to)
      with_trail += colony.trail(first, to) > 0.0 ? 1 : 0;
    EXPECT_GT(with_trail, 0);
    EXPECT_LE(with_trail, kMmasCandidateArcs);
    EXPECT_DOUBLE_EQ(colony.max_trail(), 9.0);
    EXPECT_DOUBLE_EQ(colony.min_trail(), 8.0);
    const MmasColony::TrailSpread spread = colony.trail_spread();
    EXPECT_DOUBLE_EQ(spread.min, 8.0);
    EXPECT_DOUBLE_EQ(spread.max, 9.0);
  }
}

TEST(MmasSolver, CandidateArcsGiveValidRunsSameForEveryThreadCount) {
  const Instance instance = generated_instance(5001, 4, "0.3CD");
  const MmasParams params = small_params(4, 3);
  std::vector<TraceRow> trace_one;
  const SolveResult one = run(instance, params, 5, 1, &trace_one);
  expect_valid(instance, one.solution);
  expect_not_worse_than_nn(instance, one.solution);
  EXPECT_EQ(one.stats.iterations, 3);
  ASSERT_TRUE(one.stats.details.contains("candidate_arcs"));
  EXPECT_GT(one.stats.details["fallback_steps"].get<long long>(), 0);  // the fallback was taken
  ASSERT_EQ(trace_one.size(), 3U);
  for (const int threads : {2, 3}) {
    std::vector<TraceRow> trace;
    const SolveResult many = run(instance, params, 5, threads, &trace);
    EXPECT_EQ(routes_of(many.solution), routes_of(one.solution)) << threads << " threads";
    EXPECT_EQ(many.stats.details["fallback_steps"], one.stats.details["fallback_steps"]);
    ASSERT_EQ(trace.size(), trace_one.size());
    for (std::size_t k = 0; k < trace.size(); ++k) {
      EXPECT_EQ(trace[k].iteration_best_score, trace_one[k].iteration_best_score);
      EXPECT_EQ(trace[k].iteration_best_distance, trace_one[k].iteration_best_distance);
    }
  }
  // Another seed builds other ants.
  std::vector<TraceRow> trace_other;
  (void)run(instance, params, 6, 1, &trace_other);
  ASSERT_EQ(trace_other.size(), trace_one.size());
  bool differs = false;
  for (std::size_t k = 0; k < trace_other.size(); ++k)
    differs |= trace_other[k].iteration_best_distance != trace_one[k].iteration_best_distance;
  EXPECT_TRUE(differs);
  // Below the switch the details are the paper's run's, as before.
  const SolveResult below = run(random_instance({.targets = 60, .uavs = 3, .range_factor = 0.8}), params);
  EXPECT_FALSE(below.stats.details.contains("candidate_arcs"));
}

TEST(MmasSolver, CandidateArcsUnderEveryReadingAndOnOpenToursWithScores) {
  // Open tours with scores from 1 to 9: a random instance just above the switch.
  const Instance open = random_instance(
      {.targets = 5001, .uavs = 3, .range_factor = 0.25, .seed = 21, .unit_scores = false, .closed = false});
  ASSERT_TRUE(mmas_candidate_restricted(open));
  MmasParams directed = small_params(3, 2);
  directed.trails = MmasTrails::directed;
  MmasParams every_ant = small_params(3, 2);
  every_ant.pheromone_update = MmasPheromoneUpdate::every_ant;
  every_ant.deposit = MmasDeposit::own_route;
  MmasParams all_ants = small_params(3, 2);
  all_ants.deposit = MmasDeposit::all_ants;
  all_ants.tau_max_rule = MmasTauMaxRule::best;
  for (const MmasParams& params : {directed, every_ant, all_ants}) {
    const SolveResult result = run(open, params, 2, 2);
    expect_valid(open, result.solution);
    expect_not_worse_than_nn(open, result.solution);
    EXPECT_EQ(result.stats.iterations, 2);
  }
}

// GEO coordinates have no spatial index: each node's nearest targets come from one pass over the
// targets. The routes are still valid.
TEST(MmasSolver, CandidateArcsWithoutASpatialIndex) {
  Rng rng(4);
  InstanceBuilder builder;
  builder.add_node(0, {40.0, 20.0}, 0);
  for (int k = 1; k <= 5001; ++k) builder.add_node(k, {30.0 + 20.0 * rng.uniform(), 10.0 + 20.0 * rng.uniform()}, 1);
  builder.add_node(0, {40.0, 20.0}, 0);
  builder.distance_rule({CoordinateMetric::geo, DistanceRounding::nint, true});
  const Instance provisional = builder.fleet(1, 1.0).build();
  // A short range, so that only a few hundred targets can be reached: the pass stays cheap.
  const Instance instance = provisional.with_fleet(3, 0.15 * provisional.critical_distance());
  ASSERT_TRUE(mmas_candidate_restricted(instance));
  const SolveResult result = run(instance, small_params(3, 2), 1, 1);
  expect_valid(instance, result.solution);
  expect_not_worse_than_nn(instance, result.solution);
  EXPECT_GT(objective(instance, result.solution).score, 0);
}

}  // namespace
}  // namespace uavcover
