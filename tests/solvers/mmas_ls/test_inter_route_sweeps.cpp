// The local search's inter-route sweeps screen moves before evaluate() sees them: 2-opt* skips
// the cut pairs whose four legs show no gain, exchange the swaps whose change (evaluate()'s
// arithmetic, the target's own legs read once) shows none, relocate the gaps whose insertion cost
// less the target's removal gain is no gain. Relocate and exchange also stop once every target
// has been offered since the last move, not at the end of a pass without one. Each must apply the
// same moves, in the same order, as the plain sweep that evaluates every move, pass after pass
// (written out here): a run of mmas-ls stays bit for bit what it was. Checked on random plans
// over points and asymmetric matrices, on closed tours and on open ones (where a route left with
// no targets also saves d(start, end)), with loose and binding ranges.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <vector>

#include "models/random.h"
#include "solvers/mmas_ls/local_search.h"
#include "solvers/mmas_ls/neighbours.h"
#include "solvers/mmas_ls/operators/exchange.h"
#include "solvers/mmas_ls/operators/relocate.h"
#include "solvers/mmas_ls/operators/two_opt_star.h"
#include "solvers/routes/plan.h"
#include "tests/solvers/mmas_ls/random_instances.h"
#include "validation/validator.h"

namespace uavcover::mmas_ls {
namespace {

using routes::path_length;
using routes::Plan;
using uavcover::testing::random_unit_score_instance;

// The plain sweep: for each pair of routes, every cut pair in order, each improving swap applied
// as it is met; pass after pass until one applies nothing.
void plain_two_opt_star(Plan& plan) {
  const TwoOptStar two_opt_star;
  bool again = true;
  while (again) {
    again = false;
    for (int ra = 0; ra < plan.num_routes(); ++ra) {
      for (int rb = ra + 1; rb < plan.num_routes(); ++rb) {
        for (int ia = 0; ia <= plan.route_size(ra); ++ia) {
          for (int ib = 0; ib <= plan.route_size(rb); ++ib) {
            const TwoOptStar::Move move{ra, ia, rb, ib};
            const auto delta = two_opt_star.evaluate(plan, move);
            if (delta && improves(*delta)) {
              two_opt_star.apply(plan, move);
              again = true;
            }
          }
        }
      }
    }
  }
}

// Offers each routed target, in the plan's reachable order, to `try_target` (true when it applied
// a move), pass after pass until a whole pass applies nothing: the plain sweeps' order.
template <class TryTarget>
void pass_until_nothing(Plan& plan, TryTarget try_target) {
  bool again = true;
  while (again) {
    again = false;
    for (NodeIndex u : plan.reachable()) {
      if (plan.is_routed(u) && try_target(u)) again = true;
    }
  }
}

// The plain exchange sweep: each routed target swaps with the first route neighbour of one of its
// nearest targets on another route that improves.
void plain_exchange(Plan& plan, const NearestTargetLists& neighbours) {
  const Exchange exchange;
  pass_until_nothing(plan, [&](NodeIndex u) {
    for (NodeIndex w : neighbours[static_cast<std::size_t>(u)]) {
      const int rb = plan.route_of(w);
      if (rb < 0 || rb == plan.route_of(u)) continue;
      for (int offset : {-1, 1}) {
        const Exchange::Move move{plan.route_of(u), plan.position_of(u), rb, plan.position_of(w) + offset};
        const auto delta = exchange.evaluate(plan, move);
        if (delta && improves(*delta)) {
          exchange.apply(plan, move);
          return true;
        }
      }
    }
    return false;
  });
}

// The plain relocate sweep: each routed target moves to the first gap beside one of its nearest
// targets on another route (before it, then after it) that improves, else into the first empty
// route that does.
void plain_relocate(Plan& plan, const NearestTargetLists& neighbours) {
  const Relocate relocate;
  const auto try_move = [&](NodeIndex u, int rb, int gap) {
    const Relocate::Move move{plan.route_of(u), plan.position_of(u), rb, gap};
    const auto delta = relocate.evaluate(plan, move);
    if (!delta || !improves(*delta)) return false;
    relocate.apply(plan, move);
    return true;
  };
  pass_until_nothing(plan, [&](NodeIndex u) {
    for (NodeIndex v : neighbours[static_cast<std::size_t>(u)]) {
      const int rb = plan.route_of(v);
      if (rb < 0 || rb == plan.route_of(u)) continue;
      if (try_move(u, rb, plan.position_of(v)) || try_move(u, rb, plan.position_of(v) + 1)) return true;
    }
    for (int rb = 0; rb < plan.num_routes(); ++rb) {
      if (plan.route_size(rb) == 0 && rb != plan.route_of(u) && try_move(u, rb, 0)) return true;
    }
    return false;
  });
}

// Every target, in random order, cut into `uavs` routes at random places (some may be empty).
std::vector<std::vector<NodeIndex>> random_routes(const Instance& instance, int uavs, Rng& rng) {
  std::vector<NodeIndex> order(static_cast<std::size_t>(instance.num_targets()));
  std::iota(order.begin(), order.end(), instance.first_target());
  for (std::size_t k = order.size(); k > 1; --k) std::swap(order[k - 1], order[rng.below(k)]);
  std::vector<std::size_t> cuts{0, order.size()};
  for (int r = 1; r < uavs; ++r) cuts.push_back(rng.below(order.size() + 1));
  std::sort(cuts.begin(), cuts.end());
  std::vector<std::vector<NodeIndex>> routes;
  for (std::size_t r = 0; r + 1 < cuts.size(); ++r) {
    routes.emplace_back(order.begin() + static_cast<std::ptrdiff_t>(cuts[r]),
                        order.begin() + static_cast<std::ptrdiff_t>(cuts[r + 1]));
  }
  return routes;
}

struct Case {
  int targets;
  int uavs;
  bool closed;
  bool asymmetric;
  bool binding_range;  // the range is the longest random route: a swap may not lengthen beyond it
};

class InterRouteSweeps : public ::testing::TestWithParam<Case> {};

constexpr int kNeighbours = 6;

// On random plans of case `c`: the local search's sweep of `neighbourhood` and `plain_sweep` leave
// the same routes with the same lengths, and the sweep says "changed" exactly when they moved.
// Counts the plans changed and the routes left empty.
template <class PlainSweep>
void compare_with_plain_sweep(const Case& c, Seed seed, Neighbourhood neighbourhood, PlainSweep plain_sweep,
                              int& changed_plans, int& emptied_routes) {
  Rng rng(seed + static_cast<Seed>(c.targets * 10 + c.uavs) + (c.asymmetric ? 1000 : 0) + (c.closed ? 7 : 0) +
          (c.binding_range ? 300 : 0));
  for (int trial = 0; trial < 20; ++trial) {
    const Instance loose = random_unit_score_instance(rng, c.targets, c.closed, c.asymmetric, c.uavs);
    const std::vector<std::vector<NodeIndex>> routes = random_routes(loose, c.uavs, rng);
    Distance longest = 0.0;
    for (const auto& route : routes) longest = std::max(longest, path_length(loose, route));
    const Instance instance = c.binding_range ? loose.with_fleet(c.uavs, std::max(longest, 1.0)) : loose;
    Plan start(instance);
    for (int r = 0; r < c.uavs; ++r) start.assign(r, routes[static_cast<std::size_t>(r)]);

    Plan swept = start;
    Plan plain = start;
    const bool changed = LocalSearch(instance, kNeighbours).improve(swept, neighbourhood);
    plain_sweep(plain);
    bool plain_changed = false;
    for (int r = 0; r < c.uavs; ++r) {
      EXPECT_EQ(swept.route(r), plain.route(r)) << name(neighbourhood) << ", route " << r << ", trial " << trial;
      EXPECT_EQ(swept.length(r), plain.length(r)) << name(neighbourhood) << ", route " << r << ", trial " << trial;
      plain_changed |= plain.route(r) != start.route(r);
      if (plain.route_size(r) == 0 && start.route_size(r) > 0) ++emptied_routes;
    }
    EXPECT_EQ(changed, plain_changed) << name(neighbourhood) << ", trial " << trial;
    changed_plans += changed ? 1 : 0;
    ClaimedSolution claimed;
    for (int r = 0; r < c.uavs; ++r) claimed.routes.push_back(swept.route(r));
    EXPECT_TRUE(validate_solution(instance, claimed).ok()) << name(neighbourhood) << ", trial " << trial;
  }
}

TEST_P(InterRouteSweeps, TwoOptStarAppliesTheMovesOfThePlainSweepInTheSameOrder) {
  const Case c = GetParam();
  int changed_plans = 0;
  int emptied_routes = 0;
  compare_with_plain_sweep(c, 57, Neighbourhood::two_opt_star, plain_two_opt_star, changed_plans, emptied_routes);
  EXPECT_GT(changed_plans, 0) << "the sweeps never moved anything: the comparison proves nothing";
  if (!c.closed && !c.binding_range) {
    EXPECT_GT(emptied_routes, 0) << "no swap left a route empty: the unscreened cut pairs were not exercised";
  }
}

TEST_P(InterRouteSweeps, ExchangeAppliesTheMovesOfThePlainSweepInTheSameOrder) {
  const Case c = GetParam();
  int changed_plans = 0;
  int emptied_routes = 0;
  compare_with_plain_sweep(
      c, 91, Neighbourhood::exchange,
      [](Plan& plan) { plain_exchange(plan, nearest_targets(plan.instance(), kNeighbours)); }, changed_plans,
      emptied_routes);
  EXPECT_GT(changed_plans, 0) << "the sweeps never moved anything: the comparison proves nothing";
}

TEST_P(InterRouteSweeps, RelocateAppliesTheMovesOfThePlainSweepInTheSameOrder) {
  const Case c = GetParam();
  int changed_plans = 0;
  int emptied_routes = 0;
  compare_with_plain_sweep(
      c, 23, Neighbourhood::relocate,
      [](Plan& plan) { plain_relocate(plan, nearest_targets(plan.instance(), kNeighbours)); }, changed_plans,
      emptied_routes);
  EXPECT_GT(changed_plans, 0) << "the sweeps never moved anything: the comparison proves nothing";
}

INSTANTIATE_TEST_SUITE_P(RandomPlans, InterRouteSweeps,
                         ::testing::Values(Case{8, 2, true, false, false}, Case{30, 3, false, false, false},
                                           Case{30, 4, false, false, true}, Case{40, 2, true, false, true},
                                           Case{20, 3, false, true, false}, Case{35, 4, true, true, true},
                                           Case{25, 5, false, true, true}));

}  // namespace
}  // namespace uavcover::mmas_ls
