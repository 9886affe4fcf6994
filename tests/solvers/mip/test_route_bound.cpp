// The column-generation route bound: never below the optimum (exact DP oracle), never above the arc
// model's LP, independent of the starting ng-neighbourhoods and of bidirectional pricing once
// elementary, and still valid when it is cut short. Route enumeration: lists exactly the routes a
// brute force finds above a threshold; from the bound's duals it finds an optimal solution when
// asked for the optimum, and nothing when asked for more. The distance bound of phase 2: never above
// the shortest optimal distance, and its enumeration finds that distance.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <vector>

#include <gtest/gtest.h>

#include "models/instance.h"
#include "models/random.h"
#include "solvers/exact_dp/exact_dp_solver.h"
#include "solvers/mip/mip_solver.h"
#include "solvers/registry.h"
#include "solvers/mip/route_bound.h"
#include "solvers/mip/route_enumeration.h"
#include "solvers/mip/top_formulation.h"
#include "solvers/routes/route_model.h"
#include "tests/solvers/mip/mip_oracle.h"
#include "tests/solvers/tiny_instance.h"
#include "validation/validator.h"

namespace uavcover {
namespace {

using mip::DistanceBound;
using mip::ScoreBound;
using mip::RouteBoundOptions;
using testing::make_instance;
using testing::optimal_objective;
using testing::optimum;
using testing::random_spec;
using testing::validated_score;

ScoreBound bound_of(const Instance& instance, RouteBoundOptions options = {}, Deadline deadline = Deadline()) {
  return mip::compute_score_bound(mip::build_formulation(instance), {}, options, deadline);
}

TEST(RouteBound, NeverBelowTheOptimum) {
  Rng rng(777);
  int tight = 0;
  int compared = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const Instance instance = make_instance(random_spec(rng, 4 + static_cast<int>(rng.below(8))));
    const ScoreBound bound = bound_of(instance);
    const Score best = optimum(instance);
    ASSERT_TRUE(bound.converged) << "trial " << trial;
    EXPECT_FALSE(bound.stopped) << "trial " << trial;
    EXPECT_GE(bound.bound + 1e-6, static_cast<double>(best)) << "trial " << trial;
    EXPECT_LE(bound.bound, static_cast<double>(instance.total_score()) + 1e-6) << "trial " << trial;
    tight += bound.bound < static_cast<double>(best) + 1.0 ? 1 : 0;
    // Every mix of routes is a point of the arc model's LP, so the route LP is never weaker.
    MipParams arc_model_only;
    arc_model_only.route_bound = false;
    arc_model_only.warm_start = false;
    arc_model_only.distance_phase = false;
    SolveContext context;
    const SolveResult arc = make_mip_solver(arc_model_only, mip_warm_start(arc_model_only))->solve(instance, context);
    const nlohmann::json root_lp = arc.stats.details.value("root_lp_bound", nlohmann::json());
    if (root_lp.is_number()) {
      ++compared;
      EXPECT_LE(bound.bound, root_lp.get<double>() + 1e-6) << "trial " << trial;
    }
  }
  EXPECT_GE(compared, 40);
  // It is a strong bound, not merely a valid one: most tiny instances are closed outright.
  EXPECT_GE(tight, 40);
}

TEST(RouteBound, ElementaryValueDoesNotDependOnTheStartingNeighbourhoods) {
  // With ng-sets of one target the pricing may return 2-cycles; the neighbourhoods must then grow
  // until the LP solution is elementary, and the LP over elementary routes has one value.
  Rng rng(31);
  int grew = 0;
  for (int trial = 0; trial < 25; ++trial) {
    const Instance instance = make_instance(random_spec(rng, 6 + static_cast<int>(rng.below(6))));
    // Without subset-row cuts: which cuts a run separates depends on the LP vertex it ends at.
    RouteBoundOptions eight;
    eight.subset_row_cuts = 0;
    RouteBoundOptions smallest = eight;
    smallest.initial_neighbourhood = 1;
    const ScoreBound from_one = bound_of(instance, smallest);
    const ScoreBound from_eight = bound_of(instance, eight);
    ASSERT_TRUE(from_one.converged && from_eight.converged) << "trial " << trial;
    if (from_one.elementary && from_eight.elementary) {
      EXPECT_NEAR(from_one.lp_value, from_eight.lp_value, 1e-6) << "trial " << trial;
    }
    grew += from_one.neighbourhood_growths > 0 ? 1 : 0;
  }
  EXPECT_GT(grew, 0) << "no instance exercised the neighbourhood growth";
}

TEST(RouteBound, BrokenTriangleInequalityKeepsTheBoundValid) {
  // Pricing cannot leave out targets of zero reduced profit here: skipping one may lengthen a route.
  for (const Distance range : {3.0, 4.0}) {
    const Instance fleet = testing::shortcut_instance(1, range);
    const ScoreBound bound = bound_of(fleet);
    EXPECT_TRUE(bound.converged);
    EXPECT_GE(bound.bound + 1e-6, static_cast<double>(optimum(fleet))) << range;
  }
}

TEST(RouteBound, ARouteExactlyAsLongAsTheRangeIsPriced) {
  // Base (0,0), targets (0,3), (4,3), (4,0): the one route through all three is 14 long, exactly
  // the range, and every shorter route misses one. A join of the two halves that wants room to
  // spare misses it, and the LP of the rest (pairs of targets) stays at 2.
  testing::TinySpec spec;
  spec.targets = {{0.0, 3.0}, {4.0, 3.0}, {4.0, 0.0}};
  spec.scores = {1, 1, 1};
  spec.range = 14.0;
  const Instance instance = make_instance(spec);
  ASSERT_EQ(optimum(instance), 3);
  for (const bool bidirectional : {true, false}) {
    RouteBoundOptions options;
    options.bidirectional = bidirectional;
    options.heuristic_labels_per_node = 0;
    const ScoreBound bound = bound_of(instance, options);
    EXPECT_TRUE(bound.converged) << bidirectional;
    EXPECT_GE(bound.bound + 1e-6, 3.0) << bidirectional;
  }
}

TEST(RouteBound, CutShortItStillBoundsOrClaimsNothing) {
  Rng rng(4);
  for (int trial = 0; trial < 10; ++trial) {
    const Instance instance = make_instance(random_spec(rng, 10));
    const Score best = optimum(instance);
    RouteBoundOptions starved;
    starved.label_limit = 3;
    starved.columns_per_round = 1;
    const ScoreBound limited = bound_of(instance, starved);
    if (std::isfinite(limited.bound)) {
      EXPECT_GE(limited.bound + 1e-6, static_cast<double>(best));
    }
    const ScoreBound expired = bound_of(instance, {}, Deadline(1e-9));
    EXPECT_TRUE(expired.stopped);
    EXPECT_FALSE(expired.converged);
    EXPECT_FALSE(std::isfinite(expired.bound));
  }
}

TEST(RouteBound, StartRoutesJoinTheMaster) {
  Rng rng(12);
  const Instance instance = make_instance(random_spec(rng, 8));
  const mip::TopFormulation formulation = mip::build_formulation(instance);
  // The optimal routes, in local numbering.
  SolveContext context;
  const Solution best = make_exact_dp_solver({})->solve(instance, context).solution;
  const std::vector<std::vector<int>> routes = mip::local_routes(formulation, instance, best);
  ASSERT_FALSE(routes.empty());
  const ScoreBound plain = mip::compute_score_bound(formulation, {}, {}, Deadline());
  const ScoreBound seeded = mip::compute_score_bound(formulation, routes, {}, Deadline());
  EXPECT_NEAR(plain.bound, seeded.bound, 1e-6);
}

// The packing's routes in instance numbering, checked by the validator; returns the validated score.

TEST(RouteEnumeration, FindsAnOptimumAndNothingBetter) {
  Rng rng(2024);
  int gaps = 0;
  int stopped_at_root = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const Instance instance = make_instance(random_spec(rng, 6 + static_cast<int>(rng.below(6))));
    const Objective exact = optimal_objective(instance);
    const Score best = exact.score;
    const mip::TopFormulation formulation = mip::build_formulation(instance);
    ScoreBound bound = mip::compute_score_bound(formulation, {}, {}, Deadline());
    ASSERT_TRUE(bound.converged) << "trial " << trial;
    // The enumeration prices at the dual point without the subset-row cuts' duals: never tighter.
    EXPECT_GE(bound.dual_point_bound + 1e-9, bound.bound) << "trial " << trial;
    // The route bound closes nearly every tiny instance by itself. Raising μ keeps the dual point
    // feasible and loosens its bound by m·raise, leaving a gap the enumeration has to close.
    const double raise = 0.6 + 0.4 * rng.uniform();
    bound.fleet_dual += raise;
    bound.dual_point_bound += static_cast<double>(instance.uavs()) * raise;
    // Asked for the optimum: an optimal solution is made of routes above the threshold.
    const mip::RoutePacking at_optimum = mip::pack_enumerated_routes(formulation, bound, best, mip::PackingGoal::most_score, {}, Deadline());
    ASSERT_TRUE(at_optimum.complete) << "trial " << trial << ": " << at_optimum.stopped_by;
    EXPECT_TRUE(at_optimum.found) << "trial " << trial;
    EXPECT_EQ(at_optimum.best_score, best) << "trial " << trial;
    EXPECT_EQ(validated_score(instance, formulation, at_optimum.routes), best) << "trial " << trial;
    // Stopped at CBC's root: either it already has the optimum, or its bound is one (an optimal
    // solution is a packing reaching the target).
    mip::EnumerationOptions root_only;
    root_only.packing_nodes = 0;
    const mip::RoutePacking at_root =
        mip::pack_enumerated_routes(formulation, bound, best, mip::PackingGoal::most_score, root_only, Deadline());
    if (at_root.complete) {
      EXPECT_EQ(at_root.best_score, best) << "trial " << trial;
    } else {
      ++stopped_at_root;
      EXPECT_STREQ(at_root.stopped_by, "nodes") << "trial " << trial;
      EXPECT_GE(at_root.score_bound + 1e-6, static_cast<double>(best)) << "trial " << trial;
    }
    // Asked for one less: every solution scoring at least that has all its routes listed, so the
    // packing found is still an optimum (the proof pipeline takes it as proven).
    if (best >= 1) {
      const mip::RoutePacking below =
          mip::pack_enumerated_routes(formulation, bound, best - 1, mip::PackingGoal::most_score, {}, Deadline());
      ASSERT_TRUE(below.complete && below.found) << "trial " << trial << ": " << below.stopped_by;
      EXPECT_EQ(below.best_score, best) << "trial " << trial;
    }
    // The shortest packing at the optimal score is the oracle's shortest optimal solution.
    const mip::RoutePacking shortest =
        mip::pack_enumerated_routes(formulation, bound, best, mip::PackingGoal::least_distance, {}, Deadline());
    ASSERT_TRUE(shortest.complete && shortest.found) << "trial " << trial;
    EXPECT_EQ(validated_score(instance, formulation, shortest.routes), best) << "trial " << trial;
    EXPECT_NEAR(shortest.total_distance, exact.distance, 1e-6) << "trial " << trial;
    // Asked for one more than the optimum: there is no such solution.
    const mip::RoutePacking above = mip::pack_enumerated_routes(formulation, bound, best + 1, mip::PackingGoal::most_score, {}, Deadline());
    ASSERT_TRUE(above.complete) << "trial " << trial;
    EXPECT_FALSE(above.found) << "trial " << trial;
    EXPECT_LT(above.best_score, best + 1) << "trial " << trial;
    gaps += static_cast<double>(best) + 1.0 <= bound.dual_point_bound ? 1 : 0;
  }
  // Most of them need the enumeration (the loosened bound alone does not exclude best + 1).
  EXPECT_GE(gaps, 20);
  EXPECT_GE(stopped_at_root, 1) << "no packing needed branching";
}

// A set of local targets as enumerate_routes spells it: bit (t − 1) mod 64 of word (t − 1) / 64.
using WordSet = std::vector<std::uint64_t>;

WordSet word_set(const mip::TopFormulation& f, const std::vector<int>& targets) {
  WordSet set(static_cast<std::size_t>((f.num_targets() + 63) / 64), 0);
  for (const int t : targets) set[static_cast<std::size_t>((t - 1) / 64)] |= std::uint64_t{1} << ((t - 1) % 64);
  return set;
}

// Every elementary route with reduced profit >= threshold, the shortest per target set, by trying
// every ordering of every target set on the instance's own matrix. Only sets of `live` targets
// (every target when empty) are tried: the caller prices the others out of every such route.
std::map<WordSet, Distance> brute_force_routes(const Instance& instance, const mip::TopFormulation& f,
                                               const mip::RoutePrices& prices, double threshold,
                                               std::vector<int> live = {}) {
  if (live.empty()) {
    for (int t = 1; t <= f.num_targets(); ++t) live.push_back(t);
  }
  const auto d = [&](int a, int b) { return instance.distance(f.node_of[static_cast<std::size_t>(a)], f.node_of[static_cast<std::size_t>(b)]); };
  std::map<WordSet, Distance> best;
  for (std::uint64_t subset = 1; subset < (std::uint64_t{1} << live.size()); ++subset) {
    std::vector<int> order;
    double collected = -prices.fleet;
    for (std::size_t k = 0; k < live.size(); ++k) {
      if ((subset >> k) & 1U) {
        order.push_back(live[k]);
        collected += prices.profit[static_cast<std::size_t>(live[k])];
      }
    }
    if (collected < threshold) continue;  // the length only lowers it
    std::sort(order.begin(), order.end());
    const WordSet set = word_set(f, order);
    do {
      Distance length = d(0, order.front()) + d(order.back(), f.end_node());
      for (std::size_t k = 1; k < order.size(); ++k) length += d(order[k - 1], order[k]);
      if (length > f.range_limit || collected - prices.length_weight * length < threshold) continue;
      auto [it, inserted] = best.try_emplace(set, length);
      if (!inserted) it->second = std::min(it->second, length);
    } while (std::next_permutation(order.begin(), order.end()));
  }
  return best;
}

// The listing is exactly `expected`: each route once, at the shortest length of its set, and the
// route itself visits exactly its set, once each, and is as long as claimed.
void expect_listing(const Instance& instance, const mip::TopFormulation& f, const mip::RouteEnumeration& got,
                    const std::map<WordSet, Distance>& expected, int trial) {
  ASSERT_TRUE(got.complete) << "trial " << trial << ": " << got.stopped_by;
  ASSERT_EQ(got.routes.size(), expected.size()) << "trial " << trial;
  for (const mip::EnumeratedRoute& route : got.routes) {
    const auto it = expected.find(route.targets);
    ASSERT_NE(it, expected.end()) << "trial " << trial << ": a route below the threshold or out of range";
    EXPECT_NEAR(route.length, it->second, 1e-9) << "trial " << trial;
    std::vector<int> visited = route.route;
    std::sort(visited.begin(), visited.end());
    EXPECT_EQ(std::adjacent_find(visited.begin(), visited.end()), visited.end()) << "trial " << trial;
    EXPECT_EQ(word_set(f, visited), route.targets) << "trial " << trial;
    const auto node = [&](int local) { return f.node_of[static_cast<std::size_t>(local)]; };
    Distance length = 0.0;
    int at = 0;
    for (const int t : route.route) {
      length += instance.distance(node(at), node(t));
      at = t;
    }
    length += instance.distance(node(at), node(f.end_node()));
    EXPECT_NEAR(length, route.length, 1e-9) << "trial " << trial;
  }
}

// An asymmetric matrix that breaks the triangle inequality: Euclidean lengths stretched at random.
Instance stretched_instance(Rng& rng, int targets) {
  const testing::TinySpec spec = random_spec(rng, targets);
  const Instance plain = make_instance(spec);
  DistanceMatrix d = plain.dense_distances();
  for (Eigen::Index i = 0; i < d.rows(); ++i) {
    for (Eigen::Index j = 0; j < d.cols(); ++j) d(i, j) *= 1.0 + 0.6 * rng.uniform();
  }
  InstanceBuilder builder;
  builder.name("stretched");
  for (NodeIndex v = 0; v < plain.num_nodes(); ++v) builder.add_node(static_cast<SourceId>(v), plain.score(v));
  return builder.distances(d).closed_tours(spec.closed).fleet(spec.uavs, spec.range).build();
}

TEST(RouteBound, BidirectionalPricingConvergesToTheSameBound) {
  // Joining half paths must price exactly what labelling over the whole range prices: once both
  // converge to elementary LP solutions, their values agree (and neither is below the optimum).
  Rng rng(31);
  int compared = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const int size = 6 + static_cast<int>(rng.below(7));
    const Instance instance = trial % 2 == 0 ? make_instance(random_spec(rng, size)) : stretched_instance(rng, size);
    // Exact pricing only: the heuristic rounds would find most columns before it runs.
    RouteBoundOptions exact;
    exact.heuristic_labels_per_node = 0;
    exact.subset_row_cuts = 0;  // compared LP values need the same cuts: none
    RouteBoundOptions forward_only = exact;
    forward_only.bidirectional = false;
    const ScoreBound both_ways = bound_of(instance, exact);
    const ScoreBound one_way = bound_of(instance, forward_only);
    ASSERT_TRUE(both_ways.converged && one_way.converged) << "trial " << trial;
    const double best = static_cast<double>(optimum(instance));
    EXPECT_GE(both_ways.bound + 1e-6, best) << "trial " << trial;
    if (!both_ways.elementary || !one_way.elementary) continue;
    EXPECT_NEAR(both_ways.lp_value, one_way.lp_value, 1e-6) << "trial " << trial;
    ++compared;
  }
  EXPECT_GE(compared, 30);
}

TEST(RouteBound, SmoothedDualsConvergeToTheSameBoundAndBoundWhereverTheyStop) {
  // Pricing at a mix of the best-bound and the master's duals (Wentges smoothing) changes the path,
  // not the end: the same elementary LP value as pricing at the master's duals. Stopped as soon as
  // its bound proves the optimum, the bound of a smoothed point must still be a bound.
  Rng rng(2024);
  int compared = 0;
  int smoothed = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const int size = 6 + static_cast<int>(rng.below(9));
    const Instance instance = trial % 2 == 0 ? make_instance(random_spec(rng, size)) : stretched_instance(rng, size);
    const double best = static_cast<double>(optimum(instance));
    RouteBoundOptions plain;
    plain.dual_smoothing = 0.0;
    plain.heuristic_labels_per_node = trial % 4 < 2 ? 0 : 8;
    plain.subset_row_cuts = 0;  // compared LP values need the same cuts: none
    const ScoreBound reference = bound_of(instance, plain);
    ASSERT_TRUE(reference.converged) << "trial " << trial;
    EXPECT_EQ(reference.smoothed_rounds, 0) << "trial " << trial;
    for (const double alpha : {0.5, 0.9}) {
      RouteBoundOptions options = plain;
      options.dual_smoothing = alpha;
      const ScoreBound run = bound_of(instance, options);
      ASSERT_TRUE(run.converged) << "trial " << trial << " alpha " << alpha;
      EXPECT_GE(run.bound + 1e-6, best) << "trial " << trial << " alpha " << alpha;
      EXPECT_GE(run.bound + 1e-6, run.lp_value) << "trial " << trial << " alpha " << alpha;
      smoothed += run.smoothed_rounds > 0 ? 1 : 0;
      if (run.elementary && reference.elementary) {
        EXPECT_NEAR(run.lp_value, reference.lp_value, 1e-6) << "trial " << trial << " alpha " << alpha;
        ++compared;
      }
      // Every bound is at least the LP over elementary routes: stopped just above it, at whatever
      // point it was priced, the bound must still be.
      const double floor = reference.elementary ? reference.lp_value : best;
      for (const double stop : {best + 0.5, floor + 0.25}) {
        options.stop_below = stop;
        const ScoreBound stopped = bound_of(instance, options);
        ASSERT_TRUE(std::isfinite(stopped.bound)) << "trial " << trial << " alpha " << alpha;
        EXPECT_GE(stopped.bound + 1e-6, floor) << "trial " << trial << " alpha " << alpha << " stop " << stop;
      }
    }
  }
  EXPECT_GE(compared, 50);
  EXPECT_GE(smoothed, 30) << "smoothing was hardly exercised";
}

// A subset-row cut's coefficient for a route, straight from its definition: ⌊visits of the
// triple / 2⌋ summed over the route's stretches of consecutive targets within the cut's memory.
int coefficient_by_stretches(const mip::SubsetRow& cut, const std::vector<int>& route) {
  const auto in = [](const auto& set, int t) { return std::find(set.begin(), set.end(), t) != set.end(); };
  int total = 0;
  int visits = 0;  // of the triple in the current stretch
  for (const int t : route) {
    if (!in(cut.memory, t) && !in(cut.triple, t)) {
      total += visits / 2;
      visits = 0;
    } else if (in(cut.triple, t)) {
      ++visits;
    }
  }
  return total + visits / 2;
}

// The LP over every elementary route of the instance (brute force, every order of every target set
// that fits the range) with the given subset-row cuts: what converged column generation over
// ng-routes with those cuts must reach when its solution is elementary. With limited memory two
// orders of one set may differ in their coefficients, so each distinct one is a column.
double elementary_lp_with_cuts(const Instance& instance, const mip::TopFormulation& f,
                               const std::vector<mip::SubsetRow>& cuts) {
  const auto d = [&](int a, int b) {
    return instance.distance(f.node_of[static_cast<std::size_t>(a)], f.node_of[static_cast<std::size_t>(b)]);
  };
  std::map<std::pair<std::vector<int>, std::vector<int>>, Distance> columns;  // (set, coefficients)
  const int targets = f.num_targets();
  // Depth first over elementary paths from the start; lengths only grow, so a path longer than
  // the range ends the branch.
  std::vector<int> path;
  std::vector<char> on_path(static_cast<std::size_t>(targets + 1), 0);
  const auto extend = [&](const auto& self, Distance length) -> void {
    if (!path.empty()) {
      const Distance closed = length + d(path.back(), f.end_node());
      if (closed <= f.range_limit) {
        std::vector<int> set = path;
        std::sort(set.begin(), set.end());
        std::vector<int> coefficients;
        for (const mip::SubsetRow& cut : cuts) coefficients.push_back(coefficient_by_stretches(cut, path));
        columns.try_emplace({set, coefficients}, closed);
      }
    }
    for (int t = 1; t <= targets; ++t) {
      if (on_path[static_cast<std::size_t>(t)]) continue;
      const Distance longer = length + d(path.empty() ? 0 : path.back(), t);
      if (longer > f.range_limit) continue;
      on_path[static_cast<std::size_t>(t)] = 1;
      path.push_back(t);
      self(self, longer);
      path.pop_back();
      on_path[static_cast<std::size_t>(t)] = 0;
    }
  };
  extend(extend, 0.0);
  RouteModel::Shape shape;
  shape.targets = targets;
  shape.fleet = f.uavs;
  RouteModel model(shape);
  for (const auto& [key, length] : columns) {
    std::vector<int> rows;
    double score = 0.0;
    for (const int t : key.first) {
      rows.push_back(t - 1);
      score += static_cast<double>(f.score[static_cast<std::size_t>(t)]);
    }
    model.add_route(std::move(rows), score, length);
  }
  for (std::size_t k = 0; k < cuts.size(); ++k) {
    std::vector<double> coefficients;
    for (const auto& [key, length] : columns) coefficients.push_back(static_cast<double>(key.second[k]));
    model.add_cut_row(coefficients, 1.0);
  }
  EXPECT_TRUE(model.solve_lp(Deadline()));
  return -model.lp_cost();
}

TEST(SubsetRowCut, CoefficientCountsPairsWithinTheMemoryOnly) {
  // Triple {1, 2, 3}; the memory also holds 4, not 5.
  const mip::SubsetRow cut{{1, 2, 3}, {1, 2, 3, 4}};
  for (const std::vector<int>& route : std::vector<std::vector<int>>{
           {}, {1}, {1, 2}, {1, 4, 2}, {1, 5, 2}, {5, 1, 2, 5}, {1, 2, 3}, {1, 5, 2, 3}, {1, 4, 2, 5, 3},
           {2, 4, 4, 3, 5, 1}, {1, 2, 5, 1, 2}, {4, 1, 5, 5, 2, 4}, {3, 1, 2, 1}}) {
    EXPECT_EQ(mip::subset_row_coefficient(cut, route), coefficient_by_stretches(cut, route));
  }
  EXPECT_EQ(mip::subset_row_coefficient(cut, {1, 5, 2}), 0);
  EXPECT_EQ(mip::subset_row_coefficient(cut, {1, 4, 2}), 1);
  EXPECT_EQ(mip::subset_row_coefficient(cut, {1, 5, 2, 3}), 1);
  EXPECT_EQ(mip::subset_row_coefficient(cut, {1, 2, 5, 1, 2}), 2);
  // With every target in memory it is ⌊|r ∩ S| / 2⌋.
  const mip::SubsetRow full{{1, 2, 3}, {1, 2, 3, 4, 5}};
  EXPECT_EQ(mip::subset_row_coefficient(full, {1, 5, 2, 5, 3}), 1);
  EXPECT_EQ(mip::subset_row_coefficient(full, {1, 5, 2, 3, 5, 1}), 2);
}

TEST(RouteBound, SubsetRowCutsTightenTheBoundAndPricingSeesThem) {
  // With the cuts it separated, the master's elementary LP optimum must be the LP over every
  // elementary route with those cuts (pricing that ignores or mischarges a cut's dual misses the
  // routes that beat it), never below the optimum, and never weaker than without cuts.
  Rng rng(808);
  int cut = 0;
  int tighter = 0;
  int compared = 0;
  int compared_forgetting = 0;  // ... where a cut's memory misses some target
  int repeated = 0;             // triples separated again with more memory
  for (int trial = 0; trial < 150; ++trial) {
    const int size = 8 + static_cast<int>(rng.below(3));
    const Instance instance = trial % 2 == 0 ? make_instance(random_spec(rng, size)) : stretched_instance(rng, size);
    const mip::TopFormulation f = mip::build_formulation(instance);
    const double best = static_cast<double>(optimum(instance));
    RouteBoundOptions with_cuts;
    with_cuts.subset_row_cuts = RouteBoundOptions::kMaxSubsetRowCuts;
    with_cuts.cuts_per_round = 1 + trial % 4;
    // Heuristic rounds, one-way labelling and smoothing each change which routes pricing offers.
    with_cuts.heuristic_labels_per_node = trial % 3 == 0 ? 0 : 8;
    with_cuts.bidirectional = trial % 5 != 0;
    with_cuts.dual_smoothing = trial % 4 == 1 ? 0.0 : 0.5;
    with_cuts.limited_memory_cuts = trial % 2 == 1 || trial % 3 == 0;
    RouteBoundOptions plain = with_cuts;  // the same run up to the first cut
    plain.subset_row_cuts = 0;
    const ScoreBound without = bound_of(instance, plain);
    const ScoreBound bound = bound_of(instance, with_cuts);
    ASSERT_TRUE(without.converged && bound.converged) << "trial " << trial;
    EXPECT_GE(bound.bound + 1e-6, best) << "trial " << trial;
    EXPECT_LE(bound.bound, without.bound + 1e-6) << "trial " << trial;
    EXPECT_GE(bound.dual_point_bound + 1e-9, bound.bound) << "trial " << trial;
    EXPECT_TRUE(bound.subset_rows.empty() == (bound.cut_rounds == 0)) << "trial " << trial;
    // Converged, the last round priced the master's duals and found nothing improving: the bound
    // is the LP with cuts, to pricing's threshold (a missing Σσ or an unpaid join moves it off).
    EXPECT_GE(bound.bound + 1e-6, bound.lp_value) << "trial " << trial;
    EXPECT_LE(bound.bound, bound.lp_value + instance.uavs() * 1e-7 + 1e-6) << "trial " << trial;
    if (bound.subset_rows.empty()) continue;
    ++cut;
    tighter += bound.bound < without.bound - 1e-3 ? 1 : 0;
    EXPECT_NEAR(bound.bound_before_cuts, without.bound, 1e-6) << "trial " << trial;
    // A memory holds its triple, and without limits every target.
    bool forgets = false;
    for (const mip::SubsetRow& row : bound.subset_rows) {
      EXPECT_TRUE(std::is_sorted(row.memory.begin(), row.memory.end())) << "trial " << trial;
      for (const int t : row.triple) {
        EXPECT_TRUE(std::binary_search(row.memory.begin(), row.memory.end(), t)) << "trial " << trial;
      }
      if (!with_cuts.limited_memory_cuts) {
        EXPECT_EQ(static_cast<int>(row.memory.size()), f.num_targets()) << "trial " << trial;
      }
      forgets = forgets || static_cast<int>(row.memory.size()) < f.num_targets();
    }
    // A triple comes back only with more memory than it had.
    for (std::size_t a = 0; a < bound.subset_rows.size(); ++a) {
      for (std::size_t b = a + 1; b < bound.subset_rows.size(); ++b) {
        const mip::SubsetRow& earlier = bound.subset_rows[a];
        const mip::SubsetRow& later = bound.subset_rows[b];
        if (earlier.triple != later.triple) continue;
        ++repeated;
        EXPECT_GT(later.memory.size(), earlier.memory.size()) << "trial " << trial;
        EXPECT_TRUE(std::includes(later.memory.begin(), later.memory.end(), earlier.memory.begin(),
                                  earlier.memory.end()))
            << "trial " << trial;
      }
    }
    if (!bound.elementary) continue;
    EXPECT_NEAR(bound.lp_value, elementary_lp_with_cuts(instance, f, bound.subset_rows), 1e-6) << "trial " << trial;
    ++compared;
    compared_forgetting += forgets ? 1 : 0;
  }
  EXPECT_GE(cut, 10) << "cuts were hardly separated";
  // On instances this small a cut seldom moves the LP value (another vertex has it too).
  EXPECT_GE(tighter, 1);
  EXPECT_GE(compared, 10);
  EXPECT_GE(compared_forgetting, 3) << "limited memories were hardly compared";
  EXPECT_GE(repeated, 1) << "no memory grew";
}

TEST(RouteBound, CutsWithAnyMemoryArePricedAsTheMasterCountsThem) {
  // The triples a run separates, restarted as start cuts with random memories: converged over
  // elementary routes, the LP must be the brute-force LP with exactly those memories. Pricing that
  // forgets a parity where the memory keeps it, or keeps it where the memory forgets it, charges
  // routes what their columns do not pay and stops at another value.
  Rng rng(1717);
  int compared = 0;
  int memory_mattered = 0;  // the random memories gave another LP value than full ones
  for (int trial = 0; trial < 400; ++trial) {
    const int size = 9 + static_cast<int>(rng.below(4));
    const Instance instance = trial % 2 == 0 ? make_instance(random_spec(rng, size)) : stretched_instance(rng, size);
    const mip::TopFormulation f = mip::build_formulation(instance);
    RouteBoundOptions separating;
    separating.limited_memory_cuts = false;
    const ScoreBound first = bound_of(instance, separating);
    if (first.subset_rows.empty()) continue;
    std::vector<double> values;
    for (const bool random_memory : {false, true}) {
      RouteBoundOptions options;
      options.heuristic_labels_per_node = trial % 3 == 0 ? 0 : 8;
      options.bidirectional = trial % 4 != 0;
      options.start_cuts = first.subset_rows;
      options.subset_row_cuts = static_cast<int>(options.start_cuts.size());  // no more
      if (random_memory) {
        for (mip::SubsetRow& cut : options.start_cuts) {
          cut.memory.clear();
          for (int t = 1; t <= f.num_targets(); ++t) {
            const bool in_triple = std::find(cut.triple.begin(), cut.triple.end(), t) != cut.triple.end();
            if (in_triple || rng.below(4) == 0) cut.memory.push_back(t);
          }
        }
      }
      const ScoreBound run = bound_of(instance, options);
      ASSERT_TRUE(run.converged) << "trial " << trial;
      EXPECT_EQ(run.cut_rounds, 0) << "trial " << trial;
      EXPECT_GE(run.bound + 1e-6, static_cast<double>(optimum(instance))) << "trial " << trial;
      EXPECT_GE(run.bound + 1e-6, run.lp_value) << "trial " << trial;
      EXPECT_LE(run.bound, run.lp_value + instance.uavs() * 1e-7 + 1e-6) << "trial " << trial;
      if (!run.elementary) break;
      EXPECT_NEAR(run.lp_value, elementary_lp_with_cuts(instance, f, options.start_cuts), 1e-6)
          << "trial " << trial << (random_memory ? " random memories" : " full memories");
      values.push_back(run.lp_value);
      ++compared;
    }
    if (values.size() == 2 && values[1] > values[0] + 1e-6) ++memory_mattered;
  }
  EXPECT_GE(compared, 20);
  EXPECT_GE(memory_mattered, 3) << "the memories hardly changed the LP";
}

TEST(DistanceBound, NeverAboveTheShortestOptimalSolutionAndItsEnumerationFindsIt) {
  // Phase 2's route LP: from the oracle's optimal solution, a lower bound on the distance of every
  // solution with the optimal score; from its duals the enumeration at the oracle's distance finds
  // a packing exactly that long; with and without the heuristic pricing rounds.
  Rng rng(909);
  int solved = 0;
  int compared = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const int size = 4 + static_cast<int>(rng.below(7));
    const Instance instance = trial % 2 == 0 ? make_instance(random_spec(rng, size)) : stretched_instance(rng, size);
    SolveContext context;
    const SolveResult exact = make_exact_dp_solver({})->solve(instance, context);
    const Objective best = objective(instance, exact.solution);
    if (best.score == 0) continue;
    const mip::TopFormulation f = mip::build_formulation(instance);
    const auto routes = mip::local_routes(f, instance, exact.solution);
    for (const int heuristic : {8, 0}) {
      RouteBoundOptions options;
      options.heuristic_labels_per_node = heuristic;
      const DistanceBound lower = mip::compute_distance_bound(f, routes, best.score, options, Deadline());
      ASSERT_TRUE(lower.converged) << "trial " << trial;
      EXPECT_LE(lower.bound, best.distance + 1e-6) << "trial " << trial;
      EXPECT_LE(lower.bound, lower.lp_value + 1e-6) << "trial " << trial;
      if (heuristic == 0) {
        // Forward-only labelling at the master's duals (no smoothing) prices the same LP: the
        // same elementary value.
        RouteBoundOptions forward_only = options;
        forward_only.bidirectional = false;
        forward_only.dual_smoothing = 0.0;
        const DistanceBound one_way = mip::compute_distance_bound(f, routes, best.score, forward_only, Deadline());
        if (lower.elementary && one_way.elementary) {
          EXPECT_NEAR(lower.lp_value, one_way.lp_value, 1e-6) << "trial " << trial;
          ++compared;
        }
      }
      // The bound is often exact on tiny instances; raising μ keeps the dual point feasible and
      // lowers the bound by m·raise, leaving a gap that the enumeration has to close.
      DistanceBound loose = lower;
      const double raise = 0.5 * best.distance / static_cast<double>(instance.uavs());
      loose.fleet_dual += raise;
      loose.bound -= static_cast<double>(instance.uavs()) * raise;
      for (const DistanceBound* dual_point : {&lower, static_cast<const DistanceBound*>(&loose)}) {
        const mip::RoutePacking shortest = mip::pack_enumerated_routes(
            f, dual_point->prices(f), mip::distance_threshold(*dual_point, best.distance), best.score,
            mip::PackingGoal::least_distance, {}, Deadline());
        ASSERT_TRUE(shortest.complete && shortest.found) << "trial " << trial << ": " << shortest.stopped_by;
        EXPECT_EQ(validated_score(instance, f, shortest.routes), best.score) << "trial " << trial;
        EXPECT_NEAR(shortest.total_distance, best.distance, 1e-6) << "trial " << trial;
      }
      ++solved;
    }
  }
  EXPECT_GE(solved, 50);
  EXPECT_GE(compared, 20);
}

TEST(RouteEnumeration, ListsExactlyTheRoutesAboveTheThresholdShortestPerSet) {
  // Any duals will do (the listing does not need dual feasibility): drawn at random, with
  // thresholds from "nearly every route" to "a handful", on Euclidean and stretched matrices; the
  // route's length counts against it in half of the draws (the distance bound's prices).
  Rng rng(77);
  long long listed = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const int size = 4 + static_cast<int>(rng.below(4));
    const Instance instance = trial % 2 == 0 ? make_instance(random_spec(rng, size)) : stretched_instance(rng, size);
    const mip::TopFormulation f = mip::build_formulation(instance);
    if (f.num_targets() == 0) continue;
    mip::RoutePrices prices;
    prices.profit.assign(static_cast<std::size_t>(f.end_node() + 1), 0.0);
    prices.length_weight = (trial / 2) % 2 == 0 ? 0.0 : 1.0;
    // With the length counted, profits and thresholds on the scale of the range, so that routes of
    // a few targets can pay for their flight.
    const bool by_length = prices.length_weight > 0.0;
    for (int t = 1; t <= f.num_targets(); ++t) {
      const double scale = by_length ? 0.4 * f.range_limit : static_cast<double>(f.score[static_cast<std::size_t>(t)]);
      prices.profit[static_cast<std::size_t>(t)] = scale * (1.0 - 1.2 * rng.uniform());
    }
    prices.fleet = rng.uniform() * 3.0;
    const double threshold = by_length ? f.range_limit * (-0.6 + 0.5 * rng.uniform()) : -4.0 + 6.0 * rng.uniform();
    const auto expected = brute_force_routes(instance, f, prices, threshold);
    expect_listing(instance, f, mip::enumerate_routes(f, prices, threshold, {}, Deadline()), expected, trial);
    listed += static_cast<long long>(expected.size());
  }
  EXPECT_GE(listed, 200);  // the draws must leave routes to list
}

TEST(RouteEnumeration, ListsRoutesOnInstancesOfMoreThanOneWordOfTargets) {
  // 65–256 targets take two to four words per target set. A handful of live targets, drawn at
  // random and always with the last one (the last bit of the last word), can pay for a route;
  // every other target costs far more than any route collects, so the brute force over the live
  // ones knows the whole listing.
  Rng rng(91);
  long long listed = 0;
  int trial = 0;
  for (const int size : {65, 128, 129, 190, 256}) {
    for (int draw = 0; draw < 2; ++draw, ++trial) {
      testing::TinySpec spec = random_spec(rng, size);
      spec.range = draw % 2 == 0 ? 30.0 : 12.0;  // every target reachable, or only some
      const Instance instance = make_instance(spec);
      const mip::TopFormulation f = mip::build_formulation(instance);
      const int targets = f.num_targets();
      if (targets <= 64) continue;
      std::vector<int> live;
      for (int k = 0; k < 7; ++k) live.push_back(1 + static_cast<int>(rng.below(static_cast<std::uint64_t>(targets))));
      live.push_back(targets);  // the last bit of the last word
      std::sort(live.begin(), live.end());
      live.erase(std::unique(live.begin(), live.end()), live.end());
      mip::RoutePrices prices;
      prices.profit.assign(static_cast<std::size_t>(f.end_node() + 1), -1e6);
      for (const int t : live) {
        const double score = static_cast<double>(f.score[static_cast<std::size_t>(t)]);
        prices.profit[static_cast<std::size_t>(t)] = score * rng.uniform();
      }
      prices.fleet = rng.uniform();
      const double threshold = -3.0 + 4.0 * rng.uniform();
      const auto expected = brute_force_routes(instance, f, prices, threshold, live);
      expect_listing(instance, f, mip::enumerate_routes(f, prices, threshold, {}, Deadline()), expected, trial);
      listed += static_cast<long long>(expected.size());
    }
  }
  EXPECT_GE(listed, 200);  // the draws must leave routes to list
}

TEST(RouteEnumeration, RefusesMoreTargetsThanItsWidestSet) {
  Rng rng(92);
  testing::TinySpec spec = random_spec(rng, mip::kMaxEnumerationTargets + 1);
  spec.range = 1e3;  // every target reachable
  const Instance instance = make_instance(spec);
  const mip::TopFormulation f = mip::build_formulation(instance);
  ASSERT_GT(f.num_targets(), mip::kMaxEnumerationTargets);
  mip::RoutePrices prices;
  prices.profit.assign(static_cast<std::size_t>(f.end_node() + 1), 1.0);
  const mip::RouteEnumeration got = mip::enumerate_routes(f, prices, 0.0, {}, Deadline());
  EXPECT_FALSE(got.complete);
  EXPECT_STREQ(got.stopped_by, "targets");
  EXPECT_TRUE(got.routes.empty());
}

TEST(RouteEnumeration, GivesUpWithoutClaimingAnything) {
  Rng rng(6);
  testing::TinySpec spec = random_spec(rng, 10);
  spec.uavs = 2;
  spec.range = 20.0;
  const Instance instance = make_instance(spec);
  const Score best = optimum(instance);
  ASSERT_GT(best, 0);
  const mip::TopFormulation formulation = mip::build_formulation(instance);
  const ScoreBound bound = mip::compute_score_bound(formulation, {}, {}, Deadline());
  mip::EnumerationOptions starved;
  starved.label_limit = 1;  // the start alone
  const mip::RoutePacking limited = mip::pack_enumerated_routes(formulation, bound, best, mip::PackingGoal::most_score, starved, Deadline());
  EXPECT_FALSE(limited.complete);
  EXPECT_STREQ(limited.stopped_by, "labels");
  const ScoreBound none = mip::compute_score_bound(formulation, {}, {}, Deadline(1e-9));
  ASSERT_FALSE(std::isfinite(none.bound));
  const mip::RoutePacking without_duals = mip::pack_enumerated_routes(formulation, none, best, mip::PackingGoal::most_score, {}, Deadline());
  EXPECT_FALSE(without_duals.complete);
}

}  // namespace
}  // namespace uavcover
