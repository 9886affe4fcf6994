// "Never above optimal": on subsampled ch150 instances the MIP proves the optimal score, and
// neither NN, MMAS nor mmas-ls ever reports more (their solutions are validated, so a score above the
// optimum would mean a bug in the MIP or in the validator); MMAS with a modest budget reaches the
// optimum on at least 90% of them.
#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "instances/loader.h"
#include "solvers/mip/mip_solver.h"
#include "solvers/registry.h"
#include "tests/benchmark_data.h"
#include "validation/validator.h"

namespace uavcover {
namespace {

// MMAS as in the paper's Table 2 except for the iteration count, kept small for CI.
constexpr int kMmasIterations = 200;

struct Case {
  int targets;
  int uavs;
  std::string range;
  Seed seed;
};

std::vector<Case> cases() {
  const char* ranges[] = {"CD/2", "CD", "2CD"};
  std::vector<Case> all;
  for (int i = 0; i < 30; ++i) {
    // K runs over 10..25, m over 1..4 and FR over the three ranges, in every combination of m and
    // FR. (Before the route bound, FR = CD with 2-3 UAVs took about a minute at K = 21-25 and was
    // capped at K <= 18; the route bound proves those in about a second.)
    const int uavs = 1 + i % 4;
    const int targets = 10 + (7 * i) % 16;
    all.push_back({targets, uavs, ranges[i % 3], static_cast<Seed>(101 + i)});
  }
  return all;
}

SolveResult run(Solver& solver, const Instance& instance, Seed seed) {
  SolveContext context;
  context.seed = seed;
  return solver.solve(instance, context);
}

Score validated_score(const Instance& instance, const Solution& solution, const std::string& who) {
  ClaimedSolution claimed;
  for (const Route& route : solution.routes) claimed.routes.push_back(route.targets);
  const ValidationReport report = validate_solution(instance, claimed);
  EXPECT_TRUE(report.ok()) << who << " on " << instance.name() << ": " << report.summary();
  return report.score;
}

TEST(MipCh150, HeuristicsNeverExceedTheProvenOptimum) {
  UAVCOVER_NEED_INSTANCE("ch150");
  const std::vector<std::string> names = solver_names();
  ASSERT_NE(std::find(names.begin(), names.end(), "mmas"), names.end()) << "mmas is not registered";
  SolverOptions options;
  options.mip.distance_phase = false;  // scores only; the distance phase is tested elsewhere
  options.mmas.iterations = kMmasIterations;
  const auto mip = make_solver("mip", options);
  const auto nn = make_solver("nn", options);
  const auto mmas = make_solver("mmas", options);
  const bool have_mmas_ls = std::find(names.begin(), names.end(), "mmas-ls") != names.end();
  const auto mmas_ls = have_mmas_ls ? make_solver("mmas-ls", options) : nullptr;

  int reached = 0;
  int mmas_ls_reached = 0;
  int total = 0;
  for (const Case& c : cases()) {
    LoadOptions load;
    load.uavs = c.uavs;
    load.range = c.range;
    load.subsample = c.targets;
    load.subsample_seed = c.seed;
    const Instance instance = load_instance("ch150", load);
    SCOPED_TRACE(instance.name() + " m=" + std::to_string(c.uavs) + " FR=" + c.range);

    const SolveResult exact = run(*mip, instance, c.seed);
    ASSERT_TRUE(exact.stats.optimal);
    EXPECT_FALSE(exact.stats.details.contains("route_bound_below_start"));
    const Score optimum = validated_score(instance, exact.solution, "mip");
    ASSERT_TRUE(exact.stats.bound.has_value());
    EXPECT_EQ(*exact.stats.bound, static_cast<double>(optimum));

    const Score nn_score = validated_score(instance, run(*nn, instance, c.seed).solution, "nn");
    const Score mmas_score = validated_score(instance, run(*mmas, instance, c.seed).solution, "mmas");
    EXPECT_LE(nn_score, optimum);
    EXPECT_LE(mmas_score, optimum);
    reached += mmas_score == optimum ? 1 : 0;
    if (mmas_ls) {
      const Score ls_score = validated_score(instance, run(*mmas_ls, instance, c.seed).solution, "mmas-ls");
      EXPECT_LE(ls_score, optimum);
      mmas_ls_reached += ls_score == optimum ? 1 : 0;
    }
    ++total;
  }
  EXPECT_GE(reached * 10, total * 9) << "MMAS reached the optimum on " << reached << " of " << total;
  EXPECT_TRUE(have_mmas_ls) << "mmas-ls is not registered";
  // Not an assertion of quality (the benchmark measures that), only reported.
  std::printf("mmas-ls reached the optimum on %d of %d\n", mmas_ls_reached, total);
}

// On full ch150 the first LP alone takes seconds: when the deadline cuts it short there is no bound,
// so the MIP must not claim optimality (CBC reports its incumbent as the "best possible" then).
TEST(MipCh150, RootLpCutShortByTheDeadlineClaimsNoBound) {
  UAVCOVER_NEED_INSTANCE("ch150");
  LoadOptions load;
  load.uavs = 3;
  load.range = "CD";
  const Instance instance = load_instance("ch150", load);
  MipParams params;
  params.distance_phase = false;
  const auto solver = make_mip_solver(params, mip_warm_start(params));
  SolveContext context;
  context.deadline = Deadline(0.6);
  const SolveResult result = solver->solve(instance, context);
  const Score score = validated_score(instance, result.solution, "mip");
  EXPECT_FALSE(result.stats.optimal);
  ASSERT_TRUE(result.stats.bound.has_value());
  EXPECT_GT(*result.stats.bound, static_cast<double>(score));
}

}  // namespace
}  // namespace uavcover
