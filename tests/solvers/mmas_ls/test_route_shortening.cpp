// RouteShortening's 2-opt and Or-opt sweeps read the route from arrays of its nodes and legs and
// screen each move before evaluate() confirms it. They must apply the same moves, in the same
// order, as the plain first-improvement sweeps over every move by the operators' own evaluate():
// a run of mmas-ls stays bit for bit what it was. Checked against those plain sweeps, written out
// here, on random routes over symmetric (coordinates) and asymmetric (explicit matrix) distances.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include "models/random.h"
#include "solvers/mmas_ls/neighbours.h"
#include "solvers/mmas_ls/operators/or_opt.h"
#include "solvers/mmas_ls/operators/two_opt.h"
#include "solvers/mmas_ls/route_shortening.h"
#include "solvers/routes/plan.h"
#include "tests/solvers/mmas_ls/random_instances.h"
#include "validation/validator.h"

namespace uavcover::mmas_ls {
namespace {

using routes::Plan;
using uavcover::testing::random_unit_score_instance;

// A plan flying every target on one route, in random order.
Plan random_route(const Instance& instance, Rng& rng) {
  std::vector<NodeIndex> order(static_cast<std::size_t>(instance.num_targets()));
  std::iota(order.begin(), order.end(), instance.first_target());
  for (std::size_t k = order.size(); k > 1; --k) std::swap(order[k - 1], order[rng.below(k)]);
  Plan plan(instance);
  plan.assign(0, order);
  return plan;
}

// The plain 2-opt sweep: every reversal (i, j) in order, applied as soon as evaluate() finds it
// shorter, until a whole sweep finds nothing.
void plain_two_opt(Plan& plan, const TwoOpt& two_opt) {
  bool again = true;
  while (again) {
    again = false;
    const int size = plan.route_size(0);
    for (int i = 0; i + 1 < size; ++i) {
      for (int j = i + 1; j < size; ++j) {
        const TwoOpt::Move move{0, i, j};
        const auto delta = two_opt.evaluate(plan, move);
        if (delta && improves(*delta)) {
          two_opt.apply(plan, move);
          again = true;
        }
      }
    }
  }
}

// The plain Or-opt sweep: segments of 1, 2, 3 targets, every gap and orientation, the first
// improving move per segment; a segment whose removal saves nothing is skipped, and on symmetric
// distances a gap whose edge arithmetic shows no gain is not evaluated (the sweep has always
// screened that way).
void plain_or_opt(Plan& plan, const OrOpt& or_opt) {
  bool again = true;
  while (again) {
    again = false;
    for (int length = 1; length <= 3; ++length) {
      for (int i = 0; i + length <= plan.route_size(0); ++i) {
        const int size = plan.route_size(0);
        const int last = i + length - 1;
        const NodeIndex p = plan.node_before(0, i);
        const NodeIndex q = plan.node_after(0, last);
        const NodeIndex first_node = plan.route(0)[static_cast<std::size_t>(i)];
        const NodeIndex last_node = plan.route(0)[static_cast<std::size_t>(last)];
        const Distance removed = plan.d(p, q) - plan.d(p, first_node) - plan.d(last_node, q);
        if (removed >= 0.0) continue;
        bool moved = false;
        for (int gap = 0; gap <= size && !moved; ++gap) {
          if (gap >= i && gap <= i + length) continue;
          const NodeIndex a = plan.node_before(0, gap);
          const NodeIndex b = plan.node_at_or_end(0, gap);
          const Distance base = removed - plan.d(a, b);
          for (int reversed = 0; reversed < (length > 1 ? 2 : 1); ++reversed) {
            const Distance screen = reversed ? base + plan.d(a, last_node) + plan.d(first_node, b)
                                             : base + plan.d(a, first_node) + plan.d(last_node, b);
            if (screen >= -kDistanceTieTolerance && or_opt.symmetric()) continue;
            const OrOpt::Move move{0, i, length, gap, reversed != 0};
            const auto delta = or_opt.evaluate(plan, move);
            if (delta && improves(*delta)) {
              or_opt.apply(plan, move);
              again = moved = true;
              break;
            }
          }
        }
      }
    }
  }
}

struct Case {
  int targets;
  bool closed;
  bool asymmetric;
};

class RouteShorteningSweeps : public ::testing::TestWithParam<Case> {};

TEST_P(RouteShorteningSweeps, ApplyTheMovesOfThePlainSweepsInTheSameOrder) {
  const Case c = GetParam();
  Rng rng(31 + static_cast<Seed>(c.targets) + (c.asymmetric ? 1000 : 0) + (c.closed ? 7 : 0));
  int changed_routes = 0;
  for (int trial = 0; trial < 12; ++trial) {
    const Instance instance = random_unit_score_instance(rng, c.targets, c.closed, c.asymmetric);
    const bool symmetric = symmetric_distances(instance);
    ASSERT_EQ(symmetric, !c.asymmetric);
    const RouteShortening shortening(symmetric, nullptr);
    const TwoOpt two_opt(symmetric);
    const OrOpt or_opt(symmetric);
    const Plan start = random_route(instance, rng);

    // One sweep both ways from `from`: the same route, and the same answer to "changed?".
    const auto compare = [&](const Plan& from, auto sweep, auto plain_sweep, const char* what) {
      Plan swept = from;
      Plan plain = from;
      const bool changed = sweep(swept);
      plain_sweep(plain);
      EXPECT_EQ(swept.route(0), plain.route(0)) << what << ", trial " << trial;
      EXPECT_EQ(changed, plain.route(0) != from.route(0)) << what << ", trial " << trial;
      EXPECT_EQ(swept.length(0), plain.length(0)) << what << ", trial " << trial;
      changed_routes += changed ? 1 : 0;
      return swept;
    };
    const auto sweep_two_opt = [&](Plan& plan) { return shortening.two_opt(plan, 0); };
    const auto sweep_or_opt = [&](Plan& plan) { return shortening.or_opt(plan, 0); };
    const Plan two_opted = compare(start, sweep_two_opt, [&](Plan& plan) { plain_two_opt(plan, two_opt); }, "2-opt");
    // Or-opt from the random order itself, and from the 2-opt optimum (fewer, subtler moves).
    for (const Plan* from : {&start, &two_opted}) {
      compare(*from, sweep_or_opt, [&](Plan& plan) { plain_or_opt(plan, or_opt); }, "Or-opt");
    }
    ClaimedSolution claimed;
    claimed.routes.push_back(two_opted.route(0));
    EXPECT_TRUE(validate_solution(instance, claimed).ok());
  }
  EXPECT_GT(changed_routes, 0) << "the sweeps never moved anything: the comparison proves nothing";
}

// A few edits of the kinds the local search makes between two shortenings of a route: targets put
// in and taken out, a stretch reversed, a block moved elsewhere (which breaks the certified order).
void edit_route(Plan& plan, Rng& rng) {
  const int edits = 1 + static_cast<int>(rng.below(3));
  for (int e = 0; e < edits; ++e) {
    const int size = plan.route_size(0);
    const auto kind = rng.below(4);
    if (kind == 0 && !plan.unrouted().empty()) {
      const NodeIndex node = plan.unrouted()[rng.below(plan.unrouted().size())];
      plan.insert(0, static_cast<int>(rng.below(static_cast<std::size_t>(size) + 1)), node);
    } else if (kind == 1 && size > 1) {
      plan.erase(0, static_cast<int>(rng.below(static_cast<std::size_t>(size))));
    } else if (kind == 2 && size > 2) {
      const int first = static_cast<int>(rng.below(static_cast<std::size_t>(size) - 1));
      plan.reverse(0, first, first + 1 + static_cast<int>(rng.below(static_cast<std::size_t>(size - first - 1))));
    } else if (size > 4) {
      std::vector<NodeIndex> targets = plan.route(0);
      const auto cut = static_cast<std::ptrdiff_t>(1 + rng.below(static_cast<std::size_t>(size) - 1));
      std::rotate(targets.begin(), targets.begin() + cut, targets.end());
      plan.assign(0, std::move(targets));
    }
  }
}

// shorten() certifies the route it leaves (Plan::shortened), and the next shortening of an edited
// copy skips the moves that break only certified legs. It must end where the same shortening of an
// uncertified copy (the same route, rebuilt from its solution) ends: same route, same length, same
// answer. Chained: each round starts from the last round's certified result.
TEST_P(RouteShorteningSweeps, CertifiedRoutesShortenAsUncertifiedOnes) {
  const Case c = GetParam();
  Rng rng(77 + static_cast<Seed>(c.targets) + (c.asymmetric ? 1000 : 0) + (c.closed ? 7 : 0));
  int changed_routes = 0;
  int certified_starts = 0;
  for (int trial = 0; trial < 6; ++trial) {
    const Instance instance = random_unit_score_instance(rng, c.targets, c.closed, c.asymmetric);
    const RouteShortening shortening(symmetric_distances(instance), nullptr);
    Plan plan = random_route(instance, rng);
    // Leave some targets off the route, for the edits to put in.
    for (int k = 0; k < c.targets / 4 && plan.route_size(0) > 1; ++k) {
      plan.erase(0, static_cast<int>(rng.below(static_cast<std::size_t>(plan.route_size(0)))));
    }
    shortening.shorten(plan, 0);
    if (symmetric_distances(instance)) {
      EXPECT_EQ(plan.shortened(0), plan.route(0)) << "shorten() certifies the route it leaves";
    } else {
      EXPECT_TRUE(plan.shortened(0).empty()) << "no certificate on asymmetric distances";
    }
    for (int round = 0; round < 8; ++round) {
      edit_route(plan, rng);
      Plan uncertified = Plan::from_solution(instance, plan.to_solution());
      ASSERT_TRUE(uncertified.shortened(0).empty());
      ASSERT_EQ(uncertified.route(0), plan.route(0));
      certified_starts += plan.shortened(0).empty() ? 0 : 1;
      const bool changed = shortening.shorten(plan, 0);
      const bool plain_changed = shortening.shorten(uncertified, 0);
      EXPECT_EQ(plan.route(0), uncertified.route(0)) << "trial " << trial << ", round " << round;
      EXPECT_EQ(plan.length(0), uncertified.length(0)) << "trial " << trial << ", round " << round;
      EXPECT_EQ(changed, plain_changed) << "trial " << trial << ", round " << round;
      changed_routes += changed ? 1 : 0;
    }
  }
  EXPECT_GT(changed_routes, 0) << "the edits never left anything to shorten: the comparison proves nothing";
  if (!c.asymmetric) {
    EXPECT_GT(certified_starts, 0);
  }
}

INSTANTIATE_TEST_SUITE_P(RandomRoutes, RouteShorteningSweeps,
                         ::testing::Values(Case{3, false, false}, Case{9, true, false}, Case{30, false, false},
                                           Case{60, true, false}, Case{12, false, true}, Case{45, true, true}));

}  // namespace
}  // namespace uavcover::mmas_ls
