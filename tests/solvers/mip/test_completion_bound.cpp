// The walk bound that route enumeration prunes with, without 2-cycles, and the one pricing prunes
// with, over the targets it may visit: never below the best elementary completion a brute force
// finds (from every node, at every length left, both ways; without 2-cycles with every node the
// path may have come from), never above the plain walk bound, and below it somewhere (else the
// variant would be pointless).
#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "models/instance.h"
#include "models/random.h"
#include "solvers/mip/completion_bound.h"
#include "solvers/mip/top_formulation.h"
#include "tests/solvers/tiny_instance.h"

namespace uavcover {
namespace {

constexpr double kNone = -std::numeric_limits<double>::infinity();

// The most reduced profit a path at `node`, having visited the nodes in `visited`, can still
// collect on its way to the other depot within `left`, through targets it has not visited.
double best_elementary_completion(const mip::TopFormulation& f, const mip::PathDirection& direction,
                                  const std::vector<double>& profit, int node, Distance left, std::uint64_t visited) {
  double best = kNone;
  for (const int a : direction.arcs_on[static_cast<std::size_t>(node)]) {
    const mip::Arc& arc = f.arcs[static_cast<std::size_t>(a)];
    const int next = direction.next(arc);
    if (arc.length > left) continue;
    if (next == direction.other_depot) {
      best = std::max(best, 0.0);
      continue;
    }
    if (next == direction.depot || ((visited >> next) & 1U) != 0) continue;
    const double rest =
        best_elementary_completion(f, direction, profit, next, left - arc.length, visited | (std::uint64_t{1} << next));
    if (rest > kNone) best = std::max(best, profit[static_cast<std::size_t>(next)] + rest);
  }
  return best;
}

// A tiny instance's formulation and reduced profits of both signs, as pricing and enumeration see
// them (0 at the depots).
struct Drawn {
  mip::TopFormulation f;
  std::vector<double> profit;
};
Drawn draw(Rng& rng, int max_extra_targets) {
  const Instance instance =
      testing::make_instance(testing::random_spec(rng, 3 + static_cast<int>(rng.below(max_extra_targets))));
  Drawn drawn{mip::build_formulation(instance), {}};
  drawn.profit.assign(static_cast<std::size_t>(drawn.f.end_node() + 1), 0.0);
  for (int t = 1; t <= drawn.f.num_targets(); ++t) {
    drawn.profit[static_cast<std::size_t>(t)] = 4.0 * rng.uniform() - 1.0;
  }
  return drawn;
}

TEST(WalkBound, WithoutTwoCyclesStillBoundsEveryElementaryCompletion) {
  Rng rng(314);
  long long checked = 0;
  long long tighter = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const auto [f, profit] = draw(rng, 5);
    if (f.num_targets() == 0) continue;
    for (const mip::PathSide side : {mip::PathSide::from_start, mip::PathSide::to_end}) {
      const mip::PathDirection direction(f, side);
      const mip::WalkBound plain(f, profit, side);
      const mip::WalkBound no_two_cycles(f, profit, side, 2048, nullptr, /*two_cycle_free=*/true);
      for (int node = 0; node <= f.end_node(); ++node) {
        if (node == direction.other_depot) continue;
        // The node the path came from: none, its depot or another target (a path still at its
        // depot came from nowhere).
        std::vector<int> froms{-1};
        if (node != direction.depot) froms.push_back(direction.depot);
        for (int t = 1; node != direction.depot && t <= f.num_targets(); ++t) {
          if (t != node) froms.push_back(t);
        }
        for (const int from : froms) {
          std::uint64_t visited = std::uint64_t{1} << node;
          if (from >= 0) visited |= std::uint64_t{1} << from;
          for (int draw = 0; draw < 6; ++draw) {
            const Distance left = f.range_limit * rng.uniform();
            const double exact = best_elementary_completion(f, direction, profit, node, left, visited);
            const double bound = no_two_cycles(node, left, from);
            ASSERT_GE(bound, exact - 1e-9) << "trial " << trial << " node " << node << " from " << from;
            ASSERT_LE(bound, plain(node, left) + 1e-9) << "trial " << trial << " node " << node;
            tighter += bound < plain(node, left) - 1e-9 ? 1 : 0;
            ++checked;
          }
        }
      }
    }
  }
  EXPECT_GE(checked, 1000);
  EXPECT_GE(tighter, 1);
}

TEST(WalkBound, OverTheVisitableTargetsStillBoundsEveryCompletionThroughThem) {
  Rng rng(2718);
  long long checked = 0;
  long long tighter = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const auto [f, profit] = draw(rng, 6);
    if (f.num_targets() == 0) continue;
    std::vector<char> visitable(static_cast<std::size_t>(f.end_node() + 1), 0);
    std::uint64_t barred = 0;  // the targets a path may not visit, as if visited already
    for (int t = 1; t <= f.num_targets(); ++t) {
      visitable[static_cast<std::size_t>(t)] = rng.below(3) != 0 ? 1 : 0;
      if (!visitable[static_cast<std::size_t>(t)]) barred |= std::uint64_t{1} << t;
    }
    for (const mip::PathSide side : {mip::PathSide::from_start, mip::PathSide::to_end}) {
      const mip::PathDirection direction(f, side);
      const mip::WalkBound plain(f, profit, side);
      const mip::WalkBound over_visitable(f, profit, side, 2048, nullptr, false, &visitable);
      for (int node = 0; node <= f.end_node(); ++node) {
        const bool barred_node = f.is_target(node) && !visitable[static_cast<std::size_t>(node)];
        if (node == direction.other_depot || barred_node) continue;
        for (int draw = 0; draw < 8; ++draw) {
          const Distance left = f.range_limit * rng.uniform();
          const double exact =
              best_elementary_completion(f, direction, profit, node, left, barred | (std::uint64_t{1} << node));
          const double bound = over_visitable(node, left);
          ASSERT_GE(bound, exact - 1e-9) << "trial " << trial << " node " << node;
          ASSERT_LE(bound, plain(node, left) + 1e-9) << "trial " << trial << " node " << node;
          tighter += bound < plain(node, left) - 1e-9 ? 1 : 0;
          ++checked;
        }
      }
    }
  }
  EXPECT_GE(checked, 500);
  EXPECT_GE(tighter, 10);
}

}  // namespace
}  // namespace uavcover
