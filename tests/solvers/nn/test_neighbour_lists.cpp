// Issue 14: the k-d tree's neighbour lists are exact prefixes of the full order, and NN with them
// builds the same routes as NN scanning every target.
#include <gtest/gtest.h>

#include <algorithm>
#include <utility>
#include <vector>

#include "models/random.h"
#include "solvers/neighbour_lists.h"
#include "solvers/nn/nn_solver.h"

namespace uavcover {
namespace {

// Integer coordinates in a small box give many equal distances and coincident targets, where an
// order that only looked at the tree's own arithmetic would go wrong.
Instance random_instance(int targets, int box, Seed seed, DistanceRule rule, int uavs, double range) {
  Rng rng(seed);
  InstanceBuilder builder;
  const auto coordinate = [&] { return static_cast<double>(rng.below(static_cast<std::uint64_t>(box))); };
  const Point base{coordinate(), coordinate()};
  builder.add_node(0, base, 0);
  for (int k = 1; k <= targets; ++k) builder.add_node(k, {coordinate(), coordinate()}, 1);
  builder.add_node(0, base, 0);
  return builder.distance_rule(rule).fleet(uavs, range).build();
}

std::vector<DistanceRule> rules() {
  std::vector<DistanceRule> all;
  for (const auto rounding : {DistanceRounding::none, DistanceRounding::nint, DistanceRounding::ceil}) {
    all.push_back({CoordinateMetric::euclidean, rounding, true});
  }
  all.push_back({CoordinateMetric::att, DistanceRounding::att_up, true});
  all.push_back({CoordinateMetric::att, DistanceRounding::none, false});
  return all;
}

TEST(NeighbourLists, EveryListIsAPrefixOfTheFullOrder) {
  for (const DistanceRule& rule : rules()) {
    for (const int box : {30, 1000}) {
      const Instance instance = random_instance(400, box, 11, rule, 1, 1.0);
      ASSERT_TRUE(NeighbourLists::applies(instance));
      const NeighbourLists lists(instance, 12);
      std::size_t listed = 0;
      for (NodeIndex node = 0; node < instance.num_nodes(); ++node) {
        std::vector<std::pair<Distance, NodeIndex>> order;
        for (NodeIndex t = instance.first_target(); t <= instance.last_target(); ++t) {
          if (t != node) order.emplace_back(instance.distance(node, t), t);
        }
        std::sort(order.begin(), order.end());
        const auto list = lists.of(node);
        ASSERT_LE(list.size(), 12u);
        for (std::size_t k = 0; k < list.size(); ++k) {
          ASSERT_EQ(list[k], order[k].second) << "node " << node << " place " << k << " box " << box;
        }
        listed += list.size();
      }
      // The certain prefix is not empty in practice: on real distances nearly all 12 survive.
      EXPECT_GT(listed, static_cast<std::size_t>(instance.num_nodes()) * (box == 1000 ? 10 : 2))
          << "box " << box << " rounding " << static_cast<int>(rule.rounding);
    }
  }
}

TEST(NeighbourLists, TheExactScanAgreesWithTheTreeAndRespectsItsCandidates) {
  const Instance instance = random_instance(300, 30, 5, rules()[1], 1, 1.0);
  const NeighbourLists lists(instance, 10);
  std::vector<NodeIndex> all;
  std::vector<NodeIndex> odd;
  for (NodeIndex t = instance.first_target(); t <= instance.last_target(); ++t) {
    all.push_back(t);
    if (t % 2 == 1) odd.push_back(t);
  }
  std::vector<std::pair<Distance, NodeIndex>> scratch;
  std::vector<NodeIndex> nearest{42};  // not cleared by the caller: the scan must clear it
  for (NodeIndex node = 0; node < instance.num_nodes(); ++node) {
    nearest_among(instance, node, all, 10, scratch, nearest);
    ASSERT_EQ(nearest.size(), 10u);
    const auto certain = lists.of(node);
    for (std::size_t k = 0; k < certain.size(); ++k) ASSERT_EQ(nearest[k], certain[k]) << "node " << node;
    EXPECT_EQ(std::count(nearest.begin(), nearest.end(), node), 0);

    nearest_among(instance, node, odd, 10, scratch, nearest);
    ASSERT_EQ(nearest.size(), 10u);
    for (std::size_t k = 0; k < nearest.size(); ++k) {
      EXPECT_EQ(nearest[k] % 2, 1) << "node " << node;
      if (k > 0) {
        const Distance before = instance.distance(node, nearest[k - 1]);
        const Distance here = instance.distance(node, nearest[k]);
        EXPECT_TRUE(before < here || (before == here && nearest[k - 1] < nearest[k])) << "node " << node;
      }
    }
    // Every odd target left out is no nearer than the last one kept.
    const Distance last = instance.distance(node, nearest.back());
    for (const NodeIndex t : odd) {
      if (t != node && std::find(nearest.begin(), nearest.end(), t) == nearest.end()) {
        EXPECT_GE(instance.distance(node, t), last) << "node " << node << " target " << t;
      }
    }
  }
  nearest_among(instance, 1, std::vector<NodeIndex>{1, 2}, 5, scratch, nearest);
  EXPECT_EQ(nearest, std::vector<NodeIndex>{2});
}

TEST(NeighbourLists, GeoAndExplicitMatricesHaveNone) {
  DistanceRule geo;
  geo.metric = CoordinateMetric::geo;
  EXPECT_FALSE(NeighbourLists::applies(random_instance(20, 50, 1, geo, 1, 1.0)));
  InstanceBuilder builder;
  builder.add_node(1, 0).add_node(2, 1).add_node(1, 0);
  DistanceMatrix matrix = DistanceMatrix::Constant(3, 3, 1.0);
  matrix.diagonal().setZero();
  EXPECT_FALSE(NeighbourLists::applies(builder.distances(matrix).fleet(1, 5.0).build()));
}

TEST(NeighbourLists, NearestNeighbourRoutesAreTheSameWithAndWithoutLists) {
  for (const DistanceRule& rule : rules()) {
    for (const int box : {40, 1000}) {
      for (const double range_cd : {0.3, 1.0, 3.0}) {
        const Instance probe = random_instance(600, box, 5, rule, 1, 1.0);
        const Instance instance = probe.with_fleet(4, range_cd * probe.critical_distance());
        for (const int per_node : {1, 8}) {
          const NeighbourLists lists(instance, per_node);
          for (const NnRule nn_rule : {NnRule::nearest_reachable, NnRule::nearest_then_home}) {
            const Solution with = nearest_neighbour_routes(instance, nn_rule, &lists);
            const Solution without = nearest_neighbour_routes(instance, nn_rule, nullptr);
            ASSERT_EQ(with.routes.size(), without.routes.size());
            for (std::size_t r = 0; r < with.routes.size(); ++r) {
              ASSERT_EQ(with.routes[r].targets, without.routes[r].targets)
                  << "route " << r << " box " << box << " range " << range_cd << " k " << per_node;
            }
          }
        }
      }
    }
  }
}

}  // namespace
}  // namespace uavcover
