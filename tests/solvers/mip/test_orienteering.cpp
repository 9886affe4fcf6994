// The orienteering edge model (one UAV, symmetric closed tour): equal to the oracle in both
// phases, every cut it separates is satisfied by every feasible route (brute force), and its cuts
// fire where they should.
#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include <OsiCuts.hpp>
#include <OsiRowCut.hpp>
#include <gtest/gtest.h>

#include "models/instance.h"
#include "models/random.h"
#include "solvers/exact_dp/exact_dp_solver.h"
#include "solvers/mip/fleet_edge_bound.h"
#include "solvers/mip/mip_solver.h"
#include "solvers/mip/orienteering.h"
#include "solvers/mip/top_formulation.h"
#include "solvers/registry.h"
#include "tests/solvers/tiny_instance.h"
#include "validation/validator.h"

namespace uavcover {
namespace {

using testing::TinySpec;

SolveResult run(const std::unique_ptr<Solver>& solver, const Instance& instance, double limit_s = 0.0) {
  SolveContext context;
  context.deadline = Deadline(limit_s);
  return solver->solve(instance, context);
}

// One UAV on a closed tour, unit or Chao-like scores, ranges from "few targets" to "most".
TinySpec one_uav_spec(Rng& rng, int targets) {
  TinySpec spec = testing::random_spec(rng, targets);
  spec.closed = true;
  spec.end = spec.start;
  spec.uavs = 1;
  Distance critical = 0.0;
  for (const Point& p : spec.targets) critical = std::max(critical, 2.0 * std::hypot(p.x - spec.start.x, p.y - spec.start.y));
  const double factors[] = {0.5, 0.8, 1.0, 1.5, 2.5};
  spec.range = std::max(critical, 1.0) * factors[rng.below(5)];
  return spec;
}

// The same instance as a symmetric matrix stretched at random (it breaks the triangle inequality);
// the end depot keeps the start depot's row and column, so the tour stays closed.
Instance stretched_symmetric(Rng& rng, const TinySpec& spec) {
  const Instance plain = testing::make_instance(spec);
  DistanceMatrix d = plain.dense_distances();
  const Eigen::Index end = d.rows() - 1;
  for (Eigen::Index i = 0; i < end; ++i) {
    for (Eigen::Index j = i + 1; j < end; ++j) {
      d(i, j) *= 1.0 + 0.6 * rng.uniform();
      d(j, i) = d(i, j);
    }
  }
  for (Eigen::Index j = 0; j <= end; ++j) {
    d(end, j) = d(0, j);
    d(j, end) = d(j, 0);
  }
  d(end, end) = d(0, 0) = d(0, end) = d(end, 0) = 0.0;
  InstanceBuilder builder;
  builder.name("stretched-symmetric");
  for (NodeIndex v = 0; v < plain.num_nodes(); ++v) builder.add_node(static_cast<SourceId>(v), plain.score(v));
  return builder.distances(d).closed_tours(true).fleet(1, spec.range).build();
}

Instance draw_instance(Rng& rng, int trial, int targets) {
  const TinySpec spec = one_uav_spec(rng, targets);
  return trial % 2 == 0 ? testing::make_instance(spec) : stretched_symmetric(rng, spec);
}

TEST(Orienteering, MatchesTheOracleInBothPhases) {
  Rng rng(1717);
  for (int trial = 0; trial < 44; ++trial) {
    const Instance instance = draw_instance(rng, trial, 4 + static_cast<int>(rng.below(9)));
    for (const bool warm_start : {true, false}) {
      MipParams params;
      params.warm_start = warm_start;
      const SolveResult mip = run(make_mip_solver(params, mip_warm_start(params)), instance);
      const SolveResult dp = run(make_exact_dp_solver({}), instance);
      ClaimedSolution claimed;
      for (const Route& route : mip.solution.routes) claimed.routes.push_back(route.targets);
      const ValidationReport report = validate_solution(instance, claimed);
      ASSERT_TRUE(report.ok()) << "trial " << trial << ": " << report.summary();
      const Objective expected = objective(instance, dp.solution);
      if (expected.score == 0) continue;  // nothing reachable: the model is not built
      ASSERT_TRUE(mip.stats.details.contains("orienteering")) << "trial " << trial;
      // The root's cut loop bounds the score: never below the optimum, never above the plain LP.
      const nlohmann::json& root = mip.stats.details["orienteering"];
      ASSERT_TRUE(root["root_bound"].is_number()) << "trial " << trial;
      EXPECT_GE(root["root_bound"].get<double>() + 1e-6, static_cast<double>(expected.score)) << "trial " << trial;
      EXPECT_LE(root["root_bound"].get<double>(), mip.stats.details["root_lp_bound"].get<double>() + 1e-6) << "trial " << trial;
      EXPECT_GT(root["root_passes"].get<int>(), 0) << "trial " << trial;
      EXPECT_TRUE(mip.stats.optimal) << "trial " << trial;
      EXPECT_EQ(report.score, expected.score) << "trial " << trial;
      EXPECT_EQ(*mip.stats.bound, static_cast<double>(expected.score)) << "trial " << trial;
      EXPECT_TRUE(mip.stats.details["phase"]["distance"].value("proven", false)) << "trial " << trial;
      EXPECT_NEAR(report.total_distance, expected.distance, 1e-6) << "trial " << trial;
    }
  }
}

// Every route within range, by brute force over every ordering of every target set.
std::vector<std::vector<int>> feasible_routes(const mip::TopFormulation& f, const Instance& instance) {
  std::vector<std::vector<int>> routes{{}};
  const int targets = f.num_targets();
  for (unsigned mask = 1; mask < (1u << targets); ++mask) {
    std::vector<int> order;
    for (int t = 1; t <= targets; ++t) {
      if (mask & (1u << (t - 1))) order.push_back(t);
    }
    do {
      Route route;
      for (int t : order) route.targets.push_back(f.node_of[static_cast<std::size_t>(t)]);
      if (fits_range(route_length(instance, route), instance.flight_range())) routes.push_back(order);
    } while (std::next_permutation(order.begin(), order.end()));
  }
  return routes;
}

bool satisfies(const OsiRowCut& cut, const std::vector<double>& values) {
  double lhs = 0.0;
  const CoinPackedVector& row = cut.row();
  for (int k = 0; k < row.getNumElements(); ++k) lhs += row.getElements()[k] * values[static_cast<std::size_t>(row.getIndices()[k])];
  return lhs >= cut.lb() - 1e-9 && lhs <= cut.ub() + 1e-9;
}

TEST(Orienteering, NoCutRemovesAFeasibleRoute) {
  // Cuts separated at random fractional points and at random integral tours (many of them too
  // long, some off the base) must hold for every feasible route of the instance: with one UAV the
  // feasible solutions are exactly those routes, so this is their validity on the instance.
  Rng rng(4711);
  mip::OrienteeringCounters counters;
  long long checked_cuts = 0;
  int rejected_tours = 0;
  for (int trial = 0; trial < 30; ++trial) {
    const Instance instance = draw_instance(rng, trial, 3 + static_cast<int>(rng.below(5)));
    const mip::TopFormulation f = mip::build_formulation(instance);
    if (f.num_targets() == 0) continue;
    ASSERT_TRUE(mip::orienteering_model_applies(f, instance)) << "trial " << trial;
    const mip::OrienteeringModel model = mip::build_orienteering_model(f);
    const auto routes = feasible_routes(f, instance);
    std::vector<std::vector<double>> encoded;
    for (const auto& route : routes) {
      std::vector<double> values;
      ASSERT_TRUE(mip::encode_orienteering_route(model, route, values)) << "trial " << trial;
      // A feasible route passes the candidate check.
      OsiCuts none;
      EXPECT_EQ(mip::separate_orienteering_candidate(model, instance, values.data(), none, counters), 0)
          << "trial " << trial;
      encoded.push_back(std::move(values));
    }
    const auto expect_valid = [&](const OsiCuts& cuts) {
      for (int k = 0; k < cuts.sizeRowCuts(); ++k) {
        ++checked_cuts;
        for (std::size_t r = 0; r < encoded.size(); ++r) {
          ASSERT_TRUE(satisfies(cuts.rowCut(k), encoded[r])) << "trial " << trial << ": a cut removes route " << r;
        }
      }
    };
    for (int point = 0; point < 60; ++point) {
      // Fractional: a mix of two feasible routes, noise, and random edges.
      std::vector<double> values(static_cast<std::size_t>(model.num_columns()), 0.0);
      const auto& a = encoded[rng.below(encoded.size())];
      const auto& b = encoded[rng.below(encoded.size())];
      const double w = rng.uniform();
      for (std::size_t c = 0; c < values.size(); ++c) values[c] = w * a[c] + (1.0 - w) * b[c];
      for (std::size_t c = 0; c < values.size(); ++c) {
        if (rng.below(4) == 0) values[c] = rng.uniform() * (c < f.arcs_out[0].size() ? 2.0 : 1.0);
      }
      OsiCuts cuts;
      mip::separate_orienteering_fractional(model, values.data(), cuts, counters);
      expect_valid(cuts);
    }
    for (int point = 0; point < 30; ++point) {
      // Integral: a random tour through a random target set, maybe too long, and maybe with a
      // separate cycle beside it.
      std::vector<int> order(static_cast<std::size_t>(f.num_targets()));
      std::iota(order.begin(), order.end(), 1);
      for (std::size_t i = order.size(); i > 1; --i) std::swap(order[i - 1], order[rng.below(i)]);
      order.resize(1 + rng.below(order.size()));
      std::vector<double> values;
      if (!mip::encode_orienteering_route(model, order, values)) continue;
      OsiCuts cuts;
      const int found = mip::separate_orienteering_candidate(model, instance, values.data(), cuts, counters);
      Route route;
      for (int t : order) route.targets.push_back(f.node_of[static_cast<std::size_t>(t)]);
      const bool fits = fits_range(route_length(instance, route), instance.flight_range());
      EXPECT_EQ(found == 0, fits) << "trial " << trial;
      rejected_tours += fits ? 0 : 1;
      expect_valid(cuts);
    }
  }
  // Every family was exercised.
  EXPECT_GT(counters.subtour, 20);
  EXPECT_GT(counters.logical, 20);
  EXPECT_GT(counters.clique, 5);
  EXPECT_GT(counters.infeasible_route, 5);
  EXPECT_GT(rejected_tours, 5);
  EXPECT_GT(checked_cuts, 500);
}

TEST(Orienteering, CutsFireAndTheHeuristicsStayBelowTheProof) {
  // 40 targets, one UAV with the range of about a third of them: the proof needs subtour, logical
  // and clique cuts, and no heuristic may score above it.
  Rng rng(2024);
  TinySpec spec = testing::random_layout(rng, 40, [] { return Score{1}; });
  spec.closed = true;
  spec.end = spec.start = {5.0, 5.0};
  spec.uavs = 1;
  spec.range = 14.0;  // the farthest target is at most 2·7.1 away and back
  const Instance instance = testing::make_instance(spec);
  const SolveResult mip = run(make_mip_solver({}, mip_warm_start({})), instance);
  ASSERT_TRUE(mip.stats.optimal);
  const nlohmann::json& cuts = mip.stats.details["cuts"];
  EXPECT_GT(cuts["connectivity"].get<long long>(), 0);
  EXPECT_GT(cuts["logical"].get<long long>(), 0);
  EXPECT_GT(cuts["incompatibility"].get<long long>(), 0);
  for (const char* name : {"nn", "mmas", "mmas-ls"}) {
    SolverOptions options;
    const SolveResult heuristic = run(make_solver(name, options), instance);
    EXPECT_LE(objective(instance, heuristic.solution).score, *mip.stats.bound) << name;
  }
}

TEST(Orienteering, AppliesOnlyToOneUavOnASymmetricClosedTour) {
  Rng rng(5);
  TinySpec spec = one_uav_spec(rng, 6);
  spec.range *= 3.0;
  const auto applies = [](const Instance& instance) {
    return mip::orienteering_model_applies(mip::build_formulation(instance), instance);
  };
  EXPECT_TRUE(applies(testing::make_instance(spec)));
  TinySpec two = spec;
  two.uavs = 2;
  EXPECT_FALSE(applies(testing::make_instance(two)));
  TinySpec open = spec;
  open.closed = false;
  open.end = {spec.start.x + 1.0, spec.start.y};
  EXPECT_FALSE(applies(testing::make_instance(open)));
  // One asymmetric entry is enough to fall back to the arc model.
  const Instance plain = testing::make_instance(spec);
  DistanceMatrix d = plain.dense_distances();
  d(1, 2) += 0.25;
  InstanceBuilder builder;
  builder.name("asymmetric");
  for (NodeIndex v = 0; v < plain.num_nodes(); ++v) builder.add_node(static_cast<SourceId>(v), plain.score(v));
  const Instance asymmetric = builder.distances(d).closed_tours(true).fleet(1, spec.range).build();
  EXPECT_FALSE(applies(asymmetric));
  const SolveResult fallback = run(make_mip_solver({}, mip_warm_start({})), asymmetric);
  EXPECT_FALSE(fallback.stats.details.contains("orienteering"));
  EXPECT_TRUE(fallback.stats.optimal);
  // And the parameter switches it off.
  MipParams off;
  off.orienteering_model = false;
  const SolveResult arc = run(make_mip_solver(off, mip_warm_start(off)), plain);
  const SolveResult edges = run(make_mip_solver({}, mip_warm_start({})), plain);
  EXPECT_FALSE(arc.stats.details.contains("orienteering"));
  EXPECT_TRUE(edges.stats.details.contains("orienteering"));
  EXPECT_EQ(objective(plain, arc.solution).score, objective(plain, edges.solution).score);
  EXPECT_NEAR(objective(plain, arc.solution).distance, objective(plain, edges.solution).distance, 1e-6);
}

// --- The fleet edge bound (m >= 2): the one-route edge LP, scaled and in Lagrangian form ---------

Instance with_fleet(const Instance& instance, int uavs) {
  InstanceBuilder builder;
  builder.name(instance.name());
  for (NodeIndex v = 0; v < instance.num_nodes(); ++v) builder.add_node(static_cast<SourceId>(v), instance.score(v));
  return builder.distances(instance.dense_distances()).closed_tours(true).fleet(uavs, instance.flight_range()).build();
}

TEST(FleetEdgeBound, NeverBelowTheOptimumWithSeveralUavs) {
  // Euclidean and stretched symmetric matrices (the latter break the triangle inequality), 2-4
  // UAVs: the scaled LP's bound and the Lagrangian bound at random duals are never below the
  // oracle's optimum; the whole MIP with the stage switched on (and the route bound off, so that
  // the stage runs) still equals the oracle.
  Rng rng(1719);
  int below_plain = 0;
  int ran = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const int uavs = 2 + static_cast<int>(rng.below(3));
    const Instance instance = with_fleet(draw_instance(rng, trial, 4 + static_cast<int>(rng.below(8))), uavs);
    const mip::TopFormulation f = mip::build_formulation(instance);
    if (f.num_targets() == 0) continue;  // nothing reachable: no model to bound
    ASSERT_TRUE(mip::symmetric_closed_tours(f, instance)) << "trial " << trial;
    const Score optimum = objective(instance, run(make_exact_dp_solver({}), instance).solution).score;
    std::vector<double> duals(static_cast<std::size_t>(f.end_node()) + 1, 0.0);
    for (int t = 1; t <= f.num_targets(); ++t) {
      duals[static_cast<std::size_t>(t)] = rng.uniform() * 1.2 * static_cast<double>(f.score[static_cast<std::size_t>(t)]);
    }
    const mip::FleetEdgeBound edge = mip::compute_fleet_edge_bound(f, instance, duals, Deadline());
    ASSERT_TRUE(std::isfinite(edge.bound)) << "trial " << trial;
    ASSERT_TRUE(std::isfinite(edge.lagrangian)) << "trial " << trial;
    EXPECT_GE(edge.bound, static_cast<double>(optimum) - 1e-6) << "trial " << trial;
    EXPECT_GE(edge.lagrangian, static_cast<double>(optimum) - 1e-6) << "trial " << trial;
    EXPECT_LE(edge.bound, edge.plain + 1e-6) << "trial " << trial;
    if (edge.bound < edge.plain - 1e-3) ++below_plain;
    MipParams params;
    params.route_bound = false;
    params.fleet_edge_bound = true;
    const SolveResult mip = run(make_mip_solver(params, mip_warm_start(params)), instance);
    ASSERT_TRUE(validate_solution(instance, claim(mip.solution)).ok()) << "trial " << trial;
    EXPECT_TRUE(mip.stats.optimal) << "trial " << trial;
    EXPECT_EQ(objective(instance, mip.solution).score, optimum) << "trial " << trial;
    EXPECT_FALSE(mip.stats.details.contains("fleet_edge_bound_below_start")) << "trial " << trial;
    if (mip.stats.details.contains("fleet_edge_bound")) {
      ++ran;
      EXPECT_GE(mip.stats.details["fleet_edge_bound"]["bound"].get<double>(), static_cast<double>(optimum) - 1e-6);
    }
  }
  EXPECT_GT(below_plain, 5);  // the cuts do tighten it
  EXPECT_GT(ran, 5);
}

TEST(FleetEdgeBound, RouteProfitUpperBoundHoldsForEveryRoute) {
  // Prizes of both signs (as p − π has): the LP bound is at least the best route's prize by brute
  // force, on Euclidean and stretched matrices.
  Rng rng(1720);
  for (int trial = 0; trial < 40; ++trial) {
    const Instance instance = draw_instance(rng, trial, 3 + static_cast<int>(rng.below(5)));
    const mip::TopFormulation f = mip::build_formulation(instance);
    std::vector<double> prize(static_cast<std::size_t>(f.end_node()) + 1, 0.0);
    for (int t = 1; t <= f.num_targets(); ++t) prize[static_cast<std::size_t>(t)] = 3.0 * rng.uniform() - 1.5;
    double best = 0.0;
    for (const auto& route : feasible_routes(f, instance)) {
      double total = 0.0;
      for (int t : route) total += prize[static_cast<std::size_t>(t)];
      best = std::max(best, total);
    }
    const double upper = mip::route_profit_upper_bound(f, instance, prize, Deadline());
    EXPECT_GE(upper, best - 1e-7) << "trial " << trial;
  }
}

TEST(FleetEdgeBound, HeuristicsStayBelowIt) {
  // 40 targets, 2 and 3 UAVs: no heuristic scores above the bound.
  Rng rng(2025);
  TinySpec spec = testing::random_layout(rng, 40, [&rng] { return static_cast<Score>(1 + rng.below(5)); });
  spec.closed = true;
  spec.end = spec.start = {5.0, 5.0};
  spec.range = 12.0;
  for (const int uavs : {2, 3}) {
    spec.uavs = uavs;
    const Instance instance = testing::make_instance(spec);
    const mip::TopFormulation f = mip::build_formulation(instance);
    const mip::FleetEdgeBound edge = mip::compute_fleet_edge_bound(f, instance, {}, Deadline());
    ASSERT_TRUE(std::isfinite(edge.bound));
    for (const char* name : {"nn", "mmas", "mmas-ls"}) {
      SolverOptions options;
      const SolveResult heuristic = run(make_solver(name, options), instance);
      EXPECT_LE(static_cast<double>(objective(instance, heuristic.solution).score), edge.bound + 1e-6) << name << " m=" << uavs;
    }
  }
}

}  // namespace
}  // namespace uavcover
