// The MIP against the exact subset DP on tiny instances, plus the corners the formulation must
// get right on its own (no cuts, coincident targets, broken triangle inequality, deadlines).
#include <cmath>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "models/instance.h"
#include "models/random.h"
#include "solvers/exact_dp/exact_dp_solver.h"
#include "solvers/mip/mip_solver.h"
#include "validation/validator.h"
#include "tests/solvers/tiny_instance.h"

namespace uavcover {
namespace {

using Spec = testing::TinySpec;
using testing::make_instance;

// Tiny instances of every kind: 1-4 UAVs, unit or Chao-like integer scores, closed tours or
// distinct depots, ranges from "few targets reachable" to "nearly all".
Spec random_spec(Rng& rng, int targets) {
  Spec spec;
  spec.closed = rng.below(2) == 0;
  spec.start = {rng.uniform() * 10.0, rng.uniform() * 10.0};
  spec.end = spec.closed ? spec.start : Point{rng.uniform() * 10.0, rng.uniform() * 10.0};
  const bool unit = rng.below(2) == 0;
  for (int i = 0; i < targets; ++i) {
    spec.targets.push_back({rng.uniform() * 10.0, rng.uniform() * 10.0});
    spec.scores.push_back(unit ? 1 : static_cast<Score>(5 * (1 + rng.below(4))));
  }
  spec.uavs = 1 + static_cast<int>(rng.below(4));
  Distance critical = 0.0;
  for (const Point& p : spec.targets) {
    critical = std::max(critical, std::hypot(p.x - spec.start.x, p.y - spec.start.y) +
                                      std::hypot(p.x - spec.end.x, p.y - spec.end.y));
  }
  const double factors[] = {0.5, 0.75, 1.0, 1.5};
  spec.range = std::max(critical, 1.0) * factors[rng.below(4)];
  return spec;
}

SolveResult run(const std::unique_ptr<Solver>& solver, const Instance& instance, double limit_s = 0.0) {
  SolveContext context;
  Rng rng(context.seed);
  context.rng = &rng;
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
void expect_matches_oracle(const Instance& instance, const MipParams& params, int trial) {
  const SolveResult mip = run(make_mip_solver(params), instance);
  const SolveResult dp = run(make_exact_dp_solver({}), instance);
  const ValidationReport report = validate(instance, mip.solution);
  ASSERT_TRUE(report.ok()) << "trial " << trial << ": " << report.summary();
  const Objective expected = objective(instance, dp.solution);
  EXPECT_TRUE(mip.stats.optimal) << "trial " << trial;
  EXPECT_EQ(report.score, expected.score) << "trial " << trial;
  ASSERT_TRUE(mip.stats.bound.has_value());
  EXPECT_EQ(*mip.stats.bound, static_cast<double>(expected.score)) << "trial " << trial;
  if (params.distance_phase) {
    EXPECT_TRUE(distance_proven(mip)) << "trial " << trial;
    EXPECT_NEAR(report.total_distance, expected.distance, 1e-6) << "trial " << trial;
  }
}

TEST(Mip, MatchesOracleOnTinyRandomInstances) {
  Rng rng(424242);
  int closed = 0;
  int weighted = 0;
  for (int trial = 0; trial < 48; ++trial) {
    const Spec spec = random_spec(rng, 4 + static_cast<int>(rng.below(7)));
    closed += spec.closed ? 1 : 0;
    weighted += spec.scores[0] != 1 ? 1 : 0;
    expect_matches_oracle(make_instance(spec), MipParams{}, trial);
  }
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
    const Instance instance = make_instance(spec);
    expect_matches_oracle(instance, bare, 0);
    expect_matches_oracle(instance, MipParams{}, 1);
    const SolveResult result = run(make_mip_solver(bare), instance);
    EXPECT_EQ(objective(instance, result.solution).score, 2);
  }
}

TEST(Mip, BrokenTriangleInequalityIsHandled) {
  // An explicit matrix where target 2 is 10 from the base but 1 from targets 1 and 3, which are
  // 1 from the base: its own round trip is 20, yet 0 -> 1 -> 2 -> 3 -> 0 is 4. Raw depot distances
  // would drop target 2; the shortest-path bounds must keep it.
  InstanceBuilder builder;
  builder.name("shortcut").add_node(0, 0).add_node(1, 1).add_node(2, 1).add_node(3, 1).add_node(4, 0);
  DistanceMatrix d(5, 5);
  d << 0, 1, 10, 1, 0,  //
      1, 0, 1, 6, 1,    //
      10, 1, 0, 1, 10,  //
      1, 6, 1, 0, 1,    //
      0, 1, 10, 1, 0;
  const Instance instance = builder.distances(d).closed_tours(true).fleet(1, 4.0).build();
  expect_matches_oracle(instance, MipParams{}, 0);
  const SolveResult all = run(make_mip_solver({}), instance);
  EXPECT_EQ(objective(instance, all.solution).score, 3);
  expect_matches_oracle(instance.with_fleet(1, 3.0), MipParams{}, 1);
  expect_matches_oracle(instance.with_fleet(2, 3.0), MipParams{}, 2);
}

TEST(Mip, NothingReachable) {
  Spec spec;
  spec.targets = {{10.0, 0.0}, {0.0, 10.0}};
  spec.scores = {1, 1};
  spec.range = 5.0;
  const SolveResult result = run(make_mip_solver({}), make_instance(spec));
  EXPECT_TRUE(result.solution.routes.empty());
  EXPECT_TRUE(result.stats.optimal);
  EXPECT_EQ(result.stats.bound.value_or(-1.0), 0.0);
}

TEST(Mip, ExpiredDeadlineStillReturnsAFeasibleSolution) {
  Rng rng(5);
  Spec spec = random_spec(rng, 10);
  spec.uavs = 2;
  const Instance instance = make_instance(spec);
  const SolveResult result = run(make_mip_solver({}), instance, 1e-9);
  EXPECT_TRUE(validate(instance, result.solution).ok());
  EXPECT_TRUE(result.stats.interrupted);
  ASSERT_TRUE(result.stats.bound.has_value());
  EXPECT_GE(*result.stats.bound, static_cast<double>(objective(instance, result.solution).score));
}

TEST(Mip, ScoreOnlyWhenTheDistancePhaseIsOff) {
  Rng rng(11);
  MipParams params;
  params.distance_phase = false;
  for (int trial = 0; trial < 6; ++trial) {
    const Instance instance = make_instance(random_spec(rng, 8));
    expect_matches_oracle(instance, params, trial);
    const SolveResult result = run(make_mip_solver(params), instance);
    EXPECT_FALSE(result.stats.details["phase"]["distance"].value("ran", true));
  }
}

TEST(Mip, SameInputSameAnswer) {
  Rng rng(3);
  const Instance instance = make_instance(random_spec(rng, 10));
  const SolveResult first = run(make_mip_solver({}), instance);
  const SolveResult second = run(make_mip_solver({}), instance);
  ASSERT_EQ(first.solution.routes.size(), second.solution.routes.size());
  for (std::size_t r = 0; r < first.solution.routes.size(); ++r) {
    EXPECT_EQ(first.solution.routes[r].targets, second.solution.routes[r].targets);
  }
}

TEST(Mip, ReportsDetails) {
  Rng rng(8);
  Spec spec = random_spec(rng, 9);
  spec.uavs = 2;
  const SolveResult result = run(make_mip_solver({}), make_instance(spec));
  const nlohmann::json& details = result.stats.details;
  for (const char* key : {"bound", "optimal", "gap", "nodes", "cuts", "phase", "root_lp_bound"}) {
    EXPECT_TRUE(details.contains(key)) << key;
  }
  EXPECT_TRUE(details["cuts"].contains("connectivity"));
  EXPECT_TRUE(details["cuts"].contains("incompatibility"));
  EXPECT_TRUE(details["phase"]["score"].value("proven", false));
  // The root LP bound is a relaxation: never below the proven optimum.
  EXPECT_GE(details["root_lp_bound"].get<double>() + 1e-6, details["bound"].get<double>());
}

TEST(Mip, RejectsBadParameters) {
  MipParams params;
  params.warm_start_iterations = -1;
  EXPECT_THROW(make_mip_solver(params), std::invalid_argument);
  MipParams unknown_heuristic;
  unknown_heuristic.warm_start_solver = "vroom";
  EXPECT_THROW(make_mip_solver(unknown_heuristic), std::invalid_argument);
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
    const SolveResult result = run(make_mip_solver(params), instance);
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
