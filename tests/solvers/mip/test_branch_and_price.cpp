// Branch-and-price on the route LP: from any start below the optimum it finds an optimal solution
// (validated) and proves it; from the optimum it proves it without claiming a better one; its
// bound is never below the optimum, also when it is cut short; and the MIP's stage that runs it
// agrees with the exact DP.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

#include <gtest/gtest.h>

#include "models/instance.h"
#include "models/random.h"
#include "solvers/mip/mip_solver.h"
#include "solvers/mip/route_bound.h"
#include "solvers/mip/top_formulation.h"
#include "tests/solvers/mip/mip_oracle.h"
#include "tests/solvers/tiny_instance.h"
#include "validation/validator.h"

namespace uavcover {
namespace {

using mip::BranchingOptions;
using mip::RouteBoundOptions;
using mip::ScoreBound;
using mip::ScoreBranching;
using testing::make_instance;
using testing::optimum;
using testing::random_spec;
using testing::validated_score;

BranchingOptions branching_for(const Instance& instance) {
  BranchingOptions options;
  Score step = 0;
  for (int t = 1; t <= instance.num_targets(); ++t) step = std::gcd(step, instance.score(static_cast<NodeIndex>(t)));
  options.step = std::max<Score>(1, step);
  options.relative_margin = 2e-6;
  return options;
}

TEST(BranchAndPrice, FindsAndProvesTheOptimumFromAnyStart) {
  Rng rng(4242);
  int proven = 0;
  int runs = 0;
  int branched = 0;
  int found = 0;
  int by_arc = 0;
  int by_target = 0;
  int with_cuts = 0;
  for (int trial = 0; trial < 50; ++trial) {
    const Instance instance = make_instance(random_spec(rng, 10 + static_cast<int>(rng.below(7))));
    const Score best = optimum(instance);
    const mip::TopFormulation formulation = mip::build_formulation(instance);
    // ng-sets of one target leave the root weaker (and exercise the growth inside the tree).
    RouteBoundOptions options;
    options.initial_neighbourhood = trial % 2 == 0 ? 1 : 8;
    // Every node prices with smoothed duals by default: also without, and with heavy smoothing.
    options.dual_smoothing = std::array{0.5, 0.0, 0.9}[static_cast<std::size_t>(trial % 3)];
    const ScoreBound root = mip::compute_score_bound(formulation, {}, options, Deadline());
    ASSERT_TRUE(std::isfinite(root.bound)) << "trial " << trial;
    // The root's subset-row cuts (on by default) go into every node's master and pricing.
    with_cuts += root.subset_rows.empty() ? 0 : 1;
    const BranchingOptions branching = branching_for(instance);
    for (const Score start : {Score{0}, std::max<Score>(0, best - branching.step), best}) {
      // The tree's progress: one report per node it takes, counting those priced so far, with a
      // bound never below the optimum nor rising.
      BranchingOptions reporting = branching;
      int reports = 0;
      int priced = 0;
      double last_bound = root.bound;
      reporting.on_node = [&](int nodes, double bound, Score incumbent) {
        EXPECT_GE(nodes, priced) << "trial " << trial;
        EXPECT_LE(nodes, reports++) << "trial " << trial;
        priced = nodes;
        EXPECT_GE(bound + 1e-6, static_cast<double>(best)) << "trial " << trial;
        EXPECT_LE(bound, last_bound + 1e-9) << "trial " << trial;
        EXPECT_LE(incumbent, best) << "trial " << trial;
        last_bound = bound;
      };
      const ScoreBranching tree = mip::branch_on_targets(formulation, root, start, reporting, options, Deadline());
      EXPECT_GE(reports, tree.nodes) << "trial " << trial;
      ++runs;
      EXPECT_FALSE(tree.stopped) << "trial " << trial;
      EXPECT_GE(tree.bound + 1e-6, static_cast<double>(best)) << "trial " << trial << " start " << start;
      EXPECT_LE(tree.incumbent, best) << "trial " << trial;
      if (!tree.solution.empty()) {
        ++found;
        EXPECT_GT(tree.incumbent, start) << "trial " << trial;
        EXPECT_EQ(validated_score(instance, formulation, tree.solution), tree.incumbent) << "trial " << trial;
      }
      branched += tree.nodes > 1 ? 1 : 0;
      by_arc += tree.arc_branches > 0 ? 1 : 0;
      by_target += tree.target_branches > 0 ? 1 : 0;
      if (!tree.proven) continue;
      ++proven;
      // Proven: no solution scores more than the incumbent, so it is the optimum.
      EXPECT_EQ(tree.incumbent, std::max(start, best)) << "trial " << trial << " start " << start;
      if (start == best) {
        EXPECT_TRUE(tree.solution.empty()) << "trial " << trial;
      }
    }
  }
  // Without a deadline a run ends unproven only at a node it cannot branch on (integral flows over
  // non-elementary routes, with the ng-sets full), which these sizes never reach.
  EXPECT_EQ(proven, runs);
  EXPECT_GE(branched, 20) << "too few runs needed the tree";
  EXPECT_GE(found, 30) << "too few runs found a better solution in the tree";
  EXPECT_GE(by_arc, 3) << "too few runs branched on arcs";
  EXPECT_GE(by_target, 2) << "too few runs branched on targets";
  EXPECT_GE(with_cuts, 3) << "too few roots had subset-row cuts";
}

TEST(BranchAndPrice, FromAStarvedRootItStillFindsTheOptimum) {
  // A root cut short after one column: the first node's LP over the singletons is often whole and
  // at the step at once, before any pricing. That solution may be poor; the node must be priced
  // again against the raised step rather than closed.
  Rng rng(1717);
  int whole_first = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const Instance instance = make_instance(random_spec(rng, 8 + static_cast<int>(rng.below(7))));
    const Score best = optimum(instance);
    const mip::TopFormulation formulation = mip::build_formulation(instance);
    // One exact round and no column from it: the master holds the singletons alone.
    RouteBoundOptions starved;
    starved.heuristic_labels_per_node = 0;
    starved.stop_below = std::numeric_limits<double>::infinity();
    const ScoreBound root = mip::compute_score_bound(formulation, {}, starved, Deadline());
    ASSERT_TRUE(std::isfinite(root.bound)) << "trial " << trial;
    const ScoreBranching tree = mip::branch_on_targets(formulation, root, 0, branching_for(instance), {}, Deadline());
    ASSERT_TRUE(tree.proven) << "trial " << trial;
    EXPECT_EQ(tree.incumbent, best) << "trial " << trial;
    if (best > 0) {
      EXPECT_EQ(validated_score(instance, formulation, tree.solution), best) << "trial " << trial;
    }
    // The best m singletons fall short of the optimum: the first solution was not the last.
    whole_first += tree.nodes >= 2 ? 1 : 0;
  }
  EXPECT_GE(whole_first, 20);
}

TEST(BranchAndPrice, CutShortItStillBounds) {
  // Runs whose tree has more than one node, stopped after the first: open nodes are left, nothing
  // is claimed, and the bound still holds.
  Rng rng(99);
  int stopped = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const Instance instance = make_instance(random_spec(rng, 8 + static_cast<int>(rng.below(7))));
    const mip::TopFormulation formulation = mip::build_formulation(instance);
    RouteBoundOptions options;
    options.initial_neighbourhood = 1;
    const ScoreBound root = mip::compute_score_bound(formulation, {}, options, Deadline());
    BranchingOptions branching = branching_for(instance);
    if (mip::branch_on_targets(formulation, root, 0, branching, options, Deadline()).nodes < 2) continue;
    const Score best = optimum(instance);
    branching.node_limit = 1;
    const ScoreBranching tree = mip::branch_on_targets(formulation, root, 0, branching, options, Deadline());
    ++stopped;
    EXPECT_TRUE(tree.stopped) << "trial " << trial;
    EXPECT_FALSE(tree.proven) << "trial " << trial;
    EXPECT_GT(tree.open, 0) << "trial " << trial;
    EXPECT_GE(tree.bound + 1e-6, static_cast<double>(best)) << "trial " << trial;
  }
  EXPECT_GE(stopped, 4);
}

TEST(BranchAndPrice, TheMipStageProvesWhatTheExactDpProves) {
  // Without route enumeration and with no time for branch-and-cut to matter, the tree closes the
  // gap the route bound leaves; the MIP's answer is the exact DP's.
  MipParams params;
  params.route_enumeration = false;
  params.orienteering_model = false;
  params.distance_phase = false;
  params.warm_start_solver = "nn";
  Rng rng(8080);
  int by_tree = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const Instance instance = make_instance(random_spec(rng, 10 + static_cast<int>(rng.below(5))));
    const Score best = optimum(instance);
    SolveContext context;
    const SolveResult result = make_mip_solver(params, mip_warm_start(params))->solve(instance, context);
    ClaimedSolution claimed;
    for (const Route& route : result.solution.routes) claimed.routes.push_back(route.targets);
    const ValidationReport report = validate_solution(instance, claimed);
    ASSERT_TRUE(report.ok()) << "trial " << trial << ": " << report.summary();
    EXPECT_TRUE(result.stats.optimal) << "trial " << trial;
    EXPECT_EQ(report.score, best) << "trial " << trial;
    const nlohmann::json& details = result.stats.details;
    if (details.contains("branch_and_price") && details["branch_and_price"].value("proven", false)) ++by_tree;
  }
  EXPECT_GE(by_tree, 5) << "too few runs reached the tree";
}

}  // namespace
}  // namespace uavcover
