// The MIP against the exact subset DP on tiny instances, plus the corners the formulation must
// get right on its own (no cuts, coincident targets, broken triangle inequality, deadlines).
#include <atomic>
#include <cmath>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "models/instance.h"
#include "models/random.h"
#include "solvers/exact_dp/exact_dp_solver.h"
#include "solvers/mip/mip_solver.h"
#include "solvers/nn/nn_solver.h"
#include "solvers/registry.h"
#include "validation/validator.h"
#include "tests/solvers/tiny_instance.h"

namespace uavcover {
namespace {

using Spec = testing::TinySpec;
using testing::make_instance;
using testing::random_spec;

SolveResult run(const std::unique_ptr<Solver>& solver, const Instance& instance, double limit_s = 0.0) {
  SolveContext context;
  context.deadline = Deadline(limit_s);
  return solver->solve(instance, context);
}

ValidationReport validate(const Instance& instance, const Solution& solution) {
  ClaimedSolution claimed;
  for (const Route& route : solution.routes) claimed.routes.push_back(route.targets);
  return validate_solution(instance, claimed);
}

bool distance_proven(const SolveResult& result) {
  return result.stats.details["phase"]["distance"].value("proven", false);
}

// Solves with the MIP and the oracle; checks equal optimal scores, equal distances where phase 2
// is proven, and a valid MIP solution.
// `method`, when given, receives how phase 2 was proven ("route-enumeration" or "branch-and-cut");
// `solved`, when given, the MIP's result.
void expect_matches_oracle(const Instance& instance, const MipParams& params, int trial,
                           std::string* method = nullptr, SolveResult* solved = nullptr) {
  const SolveResult mip = run(make_mip_solver(params, mip_warm_start(params)), instance);
  if (solved != nullptr) *solved = mip;
  const SolveResult dp = run(make_exact_dp_solver({}), instance);
  const ValidationReport report = validate(instance, mip.solution);
  ASSERT_TRUE(report.ok()) << "trial " << trial << ": " << report.summary();
  const Objective expected = objective(instance, dp.solution);
  EXPECT_TRUE(mip.stats.optimal) << "trial " << trial;
  EXPECT_FALSE(mip.stats.details.contains("route_bound_below_start")) << "trial " << trial;
  EXPECT_EQ(report.score, expected.score) << "trial " << trial;
  ASSERT_TRUE(mip.stats.bound.has_value());
  EXPECT_EQ(*mip.stats.bound, static_cast<double>(expected.score)) << "trial " << trial;
  if (params.distance_phase) {
    EXPECT_TRUE(distance_proven(mip)) << "trial " << trial;
    EXPECT_NEAR(report.total_distance, expected.distance, 1e-6) << "trial " << trial;
  }
  if (method != nullptr) *method = mip.stats.details["phase"]["distance"].value("method", std::string());
}

TEST(Mip, MatchesOracleOnTinyRandomInstances) {
  Rng rng(424242);
  int closed = 0;
  int weighted = 0;
  int by_routes = 0;
  int orienteering = 0;  // one UAV on a closed tour: the orienteering model proves both phases
  for (int trial = 0; trial < 48; ++trial) {
    const Spec spec = random_spec(rng, 4 + static_cast<int>(rng.below(7)));
    closed += spec.closed ? 1 : 0;
    weighted += spec.scores[0] != 1 ? 1 : 0;
    const Instance instance = make_instance(spec);
    std::string method;
    const bool one_route = spec.uavs == 1 && spec.closed;
    orienteering += one_route ? 1 : 0;
    expect_matches_oracle(instance, MipParams{}, trial, &method);
    by_routes += method == "route-enumeration" || method == "route-bound" ? 1 : 0;
    if (one_route) {
      EXPECT_EQ(method, "branch-and-cut") << "trial " << trial;
    }
    // Without the route bound, branch-and-cut on the arc model has to find the proof alone.
    MipParams arc_model_only;
    arc_model_only.route_bound = false;
    expect_matches_oracle(instance, arc_model_only, trial, &method);
    EXPECT_TRUE(method == "branch-and-cut" || method == "none") << method;  // "none": nothing reachable
  }
  // By default phase 2 is proven by the distance route bound or route enumeration (branch-and-cut
  // only when they give up), except where the orienteering model takes both phases.
  EXPECT_GT(orienteering, 3);
  EXPECT_GT(by_routes, 40 - orienteering);
  // The mix really contains both kinds of depots and of scores.
  EXPECT_GT(closed, 5);
  EXPECT_LT(closed, 43);
  EXPECT_GT(weighted, 5);
}

TEST(Mip, FormulationIsExactWithoutAnyCutsOrWarmStart) {
  MipParams bare;
  bare.connectivity_cuts = false;
  bare.incompatibility_cuts = false;
  bare.cbc_cuts = false;
  bare.warm_start = false;
  bare.route_bound = false;
  bare.orienteering_model = false;  // the arc model alone (the orienteering model has its own tests)
  Rng rng(99);
  for (int trial = 0; trial < 12; ++trial) {
    expect_matches_oracle(make_instance(random_spec(rng, 5 + static_cast<int>(rng.below(5)))), bare, trial);
  }
}

TEST(Mip, CoincidentTargetsCannotFormAFreeCycle) {
  // Two targets at (4,0), one at (-4,0); one UAV with range 8.5 serves one side only, so the
  // optimum is 2. A (near) zero-length cycle between the pair satisfies the distance flow (within
  // LP tolerances), so a model relying on the flow alone would fly to (-4,0) and "cover" the pair
  // for free (3). Exact twins lose one arc direction in preprocessing; a pair 1e-9 apart is caught
  // by the candidate check, with every cut family switched off.
  for (const double apart : {0.0, 1e-9}) {
    SCOPED_TRACE(apart);
    Spec spec;
    spec.targets = {{4.0, 0.0}, {4.0, apart}, {-4.0, 0.0}};
    spec.scores = {1, 1, 1};
    spec.uavs = 1;
    spec.range = 8.5;
    MipParams bare;
    bare.connectivity_cuts = false;
    bare.incompatibility_cuts = false;
    bare.cbc_cuts = false;
    bare.warm_start = false;
    bare.route_bound = false;
    const Instance instance = make_instance(spec);
    expect_matches_oracle(instance, bare, 0);
    expect_matches_oracle(instance, MipParams{}, 1);
    const SolveResult result = run(make_mip_solver(bare, mip_warm_start(bare)), instance);
    EXPECT_EQ(objective(instance, result.solution).score, 2);
  }
}

TEST(Mip, BrokenTriangleInequalityIsHandled) {
  // Raw depot distances would drop target 2 (round trip 20); the shortest-path bounds must keep it.
  const Instance instance = testing::shortcut_instance(1, 4.0);
  expect_matches_oracle(instance, MipParams{}, 0);
  const SolveResult all = run(make_mip_solver({}, mip_warm_start({})), instance);
  EXPECT_EQ(objective(instance, all.solution).score, 3);
  expect_matches_oracle(instance.with_fleet(1, 3.0), MipParams{}, 1);
  expect_matches_oracle(instance.with_fleet(2, 3.0), MipParams{}, 2);
}

TEST(Mip, NothingReachable) {
  Spec spec;
  spec.targets = {{10.0, 0.0}, {0.0, 10.0}};
  spec.scores = {1, 1};
  spec.range = 5.0;
  const SolveResult result = run(make_mip_solver({}, mip_warm_start({})), make_instance(spec));
  EXPECT_TRUE(result.solution.routes.empty());
  EXPECT_TRUE(result.stats.optimal);
  EXPECT_EQ(result.stats.bound.value_or(-1.0), 0.0);
}

TEST(Mip, ExpiredDeadlineStillReturnsAFeasibleSolution) {
  Rng rng(5);
  Spec spec = random_spec(rng, 10);
  spec.uavs = 2;
  const Instance instance = make_instance(spec);
  const SolveResult result = run(make_mip_solver({}, mip_warm_start({})), instance, 1e-9);
  EXPECT_TRUE(validate(instance, result.solution).ok());
  EXPECT_TRUE(result.stats.interrupted);
  ASSERT_TRUE(result.stats.bound.has_value());
  EXPECT_GE(*result.stats.bound, static_cast<double>(objective(instance, result.solution).score));
}

// #18 item 11: the deadline is checked in every step, preprocessing (all-pairs shortest paths,
// O(n³)) included. Expired from the start, the MIP stops there and falls back to the
// nearest-neighbour routes and the routable-target bound.
TEST(Mip, ExpiredDeadlineStopsInPreprocessingWithTheTrivialBound) {
  Rng rng(11);
  Spec spec = random_spec(rng, 10);
  spec.uavs = 2;
  const Instance instance = make_instance(spec);
  const std::atomic<bool> stop{true};
  SolveContext context;
  context.deadline = Deadline(0.0, &stop);
  const SolveResult result = make_mip_solver({}, mip_warm_start({}))->solve(instance, context);
  EXPECT_TRUE(validate(instance, result.solution).ok());
  EXPECT_TRUE(result.stats.interrupted);
  EXPECT_FALSE(result.stats.optimal);
  EXPECT_EQ(result.stats.details.value("stopped_in", ""), "preprocessing");
  Score reachable = 0;
  for (NodeIndex t : instance.reachable_targets()) reachable += instance.score(t);
  EXPECT_EQ(result.stats.bound.value_or(-1.0), static_cast<double>(reachable));
}

// Wherever a tiny limit stops the MIP (preprocessing, warm start, route bound, LP build, root LP,
// branch-and-cut, phase 2), the answer is feasible, its bound is at least the optimum, and
// "optimal" is claimed only for the optimum.
TEST(Mip, TinyLimitsGiveValidAnswersAndBounds) {
  for (int trial = 0; trial < 4; ++trial) {
    Rng rng(100 + static_cast<Seed>(trial));
    Spec spec = random_spec(rng, 11);
    const Instance instance = make_instance(spec);
    const Score optimum = objective(instance, run(make_exact_dp_solver({}), instance).solution).score;
    for (const double limit : {1e-6, 1e-4, 1e-3, 3e-3, 1e-2, 3e-2}) {
      SCOPED_TRACE("trial " + std::to_string(trial) + " limit " + std::to_string(limit));
      const SolveResult result = run(make_mip_solver({}, mip_warm_start({})), instance, limit);
      const ValidationReport report = validate(instance, result.solution);
      EXPECT_TRUE(report.ok()) << report.summary();
      ASSERT_TRUE(result.stats.bound.has_value());
      EXPECT_GE(*result.stats.bound, static_cast<double>(optimum));
      EXPECT_LE(report.score, optimum);
      if (result.stats.optimal) {
        EXPECT_EQ(report.score, optimum);
      }
      EXPECT_TRUE(result.stats.interrupted || result.stats.optimal);
    }
  }
}

TEST(Mip, ScoreOnlyWhenTheDistancePhaseIsOff) {
  Rng rng(11);
  MipParams params;
  params.distance_phase = false;
  for (int trial = 0; trial < 6; ++trial) {
    const Instance instance = make_instance(random_spec(rng, 8));
    expect_matches_oracle(instance, params, trial);
    const SolveResult result = run(make_mip_solver(params, mip_warm_start(params)), instance);
    EXPECT_FALSE(result.stats.details["phase"]["distance"].value("ran", true));
  }
}

TEST(Mip, SameInputSameAnswer) {
  Rng rng(3);
  const Instance instance = make_instance(random_spec(rng, 10));
  const SolveResult first = run(make_mip_solver({}, mip_warm_start({})), instance);
  const SolveResult second = run(make_mip_solver({}, mip_warm_start({})), instance);
  ASSERT_EQ(first.solution.routes.size(), second.solution.routes.size());
  for (std::size_t r = 0; r < first.solution.routes.size(); ++r) {
    EXPECT_EQ(first.solution.routes[r].targets, second.solution.routes[r].targets);
  }
}

TEST(Mip, ReportsDetails) {
  Rng rng(8);
  Spec spec = random_spec(rng, 9);
  spec.uavs = 1;  // one UAV cannot cover every target, so phase 1 has something to prove
  const Instance instance = make_instance(spec);
  MipParams arc_model_only;
  arc_model_only.route_bound = false;
  const SolveResult result = run(make_mip_solver(arc_model_only, mip_warm_start(arc_model_only)), instance);
  const nlohmann::json& details = result.stats.details;
  for (const char* key : {"bound", "optimal", "gap", "nodes", "cuts", "phase", "root_lp_bound"}) {
    EXPECT_TRUE(details.contains(key)) << key;
  }
  EXPECT_TRUE(details["cuts"].contains("connectivity"));
  EXPECT_TRUE(details["cuts"].contains("incompatibility"));
  EXPECT_TRUE(details["phase"]["score"].value("proven", false));
  EXPECT_FALSE(details.contains("route_bound"));
  // The root LP bound is a relaxation: never below the proven optimum.
  EXPECT_GE(details["root_lp_bound"].get<double>() + 1e-6, details["bound"].get<double>());

  const SolveResult with_routes = run(make_mip_solver({}, mip_warm_start({})), instance);
  const nlohmann::json& route_bound = with_routes.stats.details["route_bound"];
  for (const char* key : {"bound", "converged", "elementary", "lp_value", "rounds", "columns", "labels", "time_s"}) {
    EXPECT_TRUE(route_bound.contains(key)) << key;
  }
  // Column generation ends converged, or early once its bound proves the warm start.
  EXPECT_TRUE(route_bound.value("converged", false) || route_bound.value("reached_stop_below", false));
  EXPECT_GE(route_bound["bound"].get<double>() + 1e-6, details["bound"].get<double>());
  EXPECT_EQ(with_routes.stats.bound, result.stats.bound);
}

TEST(Mip, ReportsTheRouteBoundsRoundsAndBoundAsProgress) {
  // The route bound reports after every exact pricing round, named, with rising round counts and a
  // bound never below the optimum (branch-and-price's reports: test_branch_and_price).
  MipParams params;
  params.orienteering_model = false;
  Rng rng(2024);
  int reported = 0;
  for (int trial = 0; trial < 12; ++trial) {
    const Instance instance = make_instance(random_spec(rng, 8 + static_cast<int>(rng.below(5))));
    std::vector<Progress> seen;
    SolveContext context;
    context.progress = [&](const Progress& progress) { seen.push_back(progress); };
    const SolveResult result = make_mip_solver(params, mip_warm_start(params))->solve(instance, context);
    ASSERT_TRUE(result.stats.optimal) << "trial " << trial;
    const Score optimum = objective(instance, result.solution).score;
    long long last_round = 0;
    for (const Progress& progress : seen) {
      if (progress.stage != "route bound") continue;
      EXPECT_GT(progress.iteration, last_round) << "trial " << trial;
      last_round = progress.iteration;
      ASSERT_TRUE(progress.bound.has_value()) << "trial " << trial;
      EXPECT_GE(*progress.bound + 1e-6, static_cast<double>(optimum)) << "trial " << trial;
      EXPECT_LE(progress.best_score, optimum) << "trial " << trial;
    }
    const nlohmann::json& details = result.stats.details;
    const int rounds = details.contains("route_bound") ? details.at("route_bound").value("rounds", 0) : 0;
    EXPECT_EQ(last_round, rounds) << "trial " << trial;
    reported += last_round > 0 ? 1 : 0;
  }
  EXPECT_GE(reported, 8);
}

TEST(Mip, EnumerationStarvedOfPartialPathsGivesUpAndBranchAndCutStillProves) {
  // With room for one partial path, every enumeration that runs gives up ("labels") and claims
  // nothing; the run is still proven optimal, in both phases, by branch-and-cut.
  MipParams starved;
  starved.enumeration_labels = 1;
  starved.orienteering_model = false;  // keep the route stages for one UAV too
  Rng rng(515);
  int gave_up = 0;
  for (int trial = 0; trial < 16; ++trial) {
    const Instance instance = make_instance(random_spec(rng, 5 + static_cast<int>(rng.below(5))));
    SolveResult result;
    expect_matches_oracle(instance, starved, trial, nullptr, &result);
    for (const char* key : {"route_enumeration", "distance_bound_enumeration", "distance_enumeration"}) {
      if (!result.stats.details.contains(key)) continue;
      EXPECT_FALSE(result.stats.details[key].value("complete", true)) << "trial " << trial << " " << key;
      EXPECT_EQ(result.stats.details[key].value("stopped_by", std::string()), "labels") << "trial " << trial;
      ++gave_up;
    }
    EXPECT_NE(result.stats.details["phase"]["distance"].value("method", std::string()), "route-enumeration")
        << "trial " << trial;
  }
  EXPECT_GE(gave_up, 8);
}

TEST(Mip, DetailsHoldOnlyTheDocumentedKeys) {
  // The keys mip_solver.h and docs/mip.md list; a key written anywhere else fails here.
  const std::set<std::string> documented = {
      "step_times_s", "stopped_in", "reachable_targets", "arcs", "conflict_pairs", "warm_start", "route_bound",
      "route_bound_below_start", "fleet_edge_bound", "fleet_edge_bound_below_start", "route_enumeration",
      "branch_and_price",
      "route_bound_cap", "distance_route_bound",
      "distance_bound_enumeration", "route_bound_distance_phase", "distance_enumeration", "bound", "optimal", "gap",
      "nodes", "cuts", "separation_calls", "rejected_incumbents", "root_lp_bound", "phase", "repaired",
      "orienteering"};
  MipParams defaults;
  MipParams arc_model_only;
  arc_model_only.route_bound = false;
  MipParams no_enumeration;
  no_enumeration.route_enumeration = false;
  MipParams cold;
  cold.warm_start = false;
  MipParams score_only;
  score_only.distance_phase = false;
  std::set<std::string> seen;
  Rng rng(31);
  for (int trial = 0; trial < 6; ++trial) {
    const Instance instance = make_instance(random_spec(rng, 5 + trial));
    for (const MipParams& params : {defaults, arc_model_only, no_enumeration, cold, score_only}) {
      for (const double limit : {0.0, 1e-9}) {
        const SolveResult result = run(make_mip_solver(params, mip_warm_start(params)), instance, limit);
        for (const auto& [key, value] : result.stats.details.items()) {
          EXPECT_TRUE(documented.count(key) == 1) << "undocumented details key " << key;
          seen.insert(key);
        }
      }
    }
  }
  // The runs reach most stages: the keys every finished run writes and those of each stage.
  for (const char* key : {"step_times_s", "stopped_in", "warm_start", "route_bound", "route_bound_cap",
                          "distance_route_bound", "phase", "root_lp_bound"}) {
    EXPECT_TRUE(seen.count(key) == 1) << key;
  }
}

TEST(Mip, TheWarmStartHeuristicIsTheOneGivenAtConstruction) {
  Rng rng(12);
  Spec spec = random_spec(rng, 9);
  spec.uavs = 2;
  const Instance instance = make_instance(spec);
  const SolveResult oracle = run(make_exact_dp_solver({}), instance);
  int calls = 0;
  Seed seen_seed = 0;
  WarmStartHeuristic given{"oracle", [&](const Instance&, SolveContext& context) {
                             ++calls;
                             seen_seed = context.seed;
                             return oracle.solution;
                           }};
  MipParams params;
  params.warm_start_solver = "mmas-ls";  // the parameter names one; the injected one is run
  const SolveResult result = run(make_mip_solver(params, given), instance);
  EXPECT_EQ(calls, 1);
  // The run's own seed: the warm start is what the heuristic alone returns with that seed.
  EXPECT_EQ(seen_seed, SolveContext{}.seed);
  ASSERT_TRUE(result.stats.optimal);
  // The better of NN and the given heuristic's solution is the warm start.
  const bool oracle_wins =
      is_better(objective(instance, oracle.solution), objective(instance, nearest_neighbour_routes(instance)));
  EXPECT_EQ(result.stats.details["warm_start"]["source"], oracle_wins ? "oracle" : "nn");
  // Without one, NN alone.
  const SolveResult nn_only = run(make_mip_solver(params, WarmStartHeuristic{}), instance);
  EXPECT_EQ(nn_only.stats.details["warm_start"]["source"], "nn");
  EXPECT_EQ(objective(instance, nn_only.solution).score, objective(instance, result.solution).score);
}

TEST(Mip, RejectsBadParameters) {
  MipParams params;
  params.warm_start_iterations = -1;
  EXPECT_THROW(make_mip_solver(params, mip_warm_start(params)), std::invalid_argument);
  MipParams unknown_heuristic;
  unknown_heuristic.warm_start_solver = "vroom";
  EXPECT_THROW(make_mip_solver(unknown_heuristic, mip_warm_start(unknown_heuristic)), std::invalid_argument);
  for (const double share : {0.0, -0.5, 1.5}) {
    MipParams bad_share;
    bad_share.route_bound_share = share;
    EXPECT_THROW(make_mip_solver(bad_share, mip_warm_start(bad_share)), std::invalid_argument) << share;
  }
  for (const double weight : {-0.1, 1.0, 1.5}) {
    MipParams bad_smoothing;
    bad_smoothing.dual_smoothing = weight;
    EXPECT_THROW(make_mip_solver(bad_smoothing, mip_warm_start(bad_smoothing)), std::invalid_argument) << weight;
  }
}

TEST(Mip, EveryWarmStartGivesTheSameOptimum) {
  Rng rng(21);
  Spec spec = random_spec(rng, 9);
  spec.uavs = 2;
  const Instance instance = make_instance(spec);
  Score optimum = -1;
  for (const char* heuristic : {"nn", "mmas", "mmas-ls"}) {
    MipParams params;
    params.warm_start_solver = heuristic;
    const SolveResult result = run(make_mip_solver(params, mip_warm_start(params)), instance);
    ASSERT_TRUE(result.stats.optimal) << heuristic;
    const std::string source = result.stats.details["warm_start"]["source"].get<std::string>();
    // The heuristic's solution is used only when it beats NN's.
    EXPECT_TRUE(source == "nn" || source == heuristic) << heuristic << " gave source " << source;
    const Score score = objective(instance, result.solution).score;
    if (optimum < 0) optimum = score;
    EXPECT_EQ(score, optimum) << heuristic;
  }
}

}  // namespace
}  // namespace uavcover
