#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "models/instance.h"
#include "models/random.h"
#include "models/solution.h"

namespace uavcover {
namespace {

Instance square(int uavs, Distance range) {
  // Base at the origin, targets at the corners of a unit square, end depot = base.
  InstanceBuilder builder;
  builder.name("square").add_node(1, {0, 0}, 0);
  builder.add_node(2, {1, 0}, 1).add_node(3, {1, 1}, 1).add_node(4, {0, 1}, 1);
  builder.add_node(1, {0, 0}, 0).fleet(uavs, range);
  return builder.build();
}

TEST(Instance, LayoutAndDerivedFigures) {
  const Instance instance = square(2, 3.0);
  EXPECT_EQ(instance.num_targets(), 3);
  EXPECT_EQ(instance.end_depot(), 4);
  EXPECT_TRUE(instance.closed_tours());
  EXPECT_TRUE(instance.unit_scores());
  EXPECT_EQ(instance.total_score(), 3);
  EXPECT_DOUBLE_EQ(instance.critical_distance(), 2.0 * std::sqrt(2.0));
  EXPECT_EQ(instance.target_with_source_id(3), 2);
  EXPECT_FALSE(instance.target_with_source_id(1).has_value());  // the base is not a target
  EXPECT_EQ(instance.reachable_targets().size(), 3U);
  EXPECT_EQ(square(1, 2.5).reachable_targets().size(), 2U);  // the diagonal corner needs 2.83
}

TEST(Instance, RejectsBadFleetAndData) {
  EXPECT_THROW(square(0, 1.0), std::invalid_argument);
  EXPECT_THROW(square(1, 0.0), std::invalid_argument);
  EXPECT_THROW(square(1, -1.0), std::invalid_argument);
  EXPECT_THROW(square(1, std::nan("")), std::invalid_argument);
  EXPECT_THROW(square(1, 1.0).with_fleet(1, INFINITY), std::invalid_argument);

  InstanceBuilder duplicate;
  duplicate.add_node(1, {0, 0}, 0).add_node(2, {1, 0}, 1).add_node(2, {2, 0}, 1).add_node(1, {0, 0}, 0);
  EXPECT_THROW(duplicate.build(), std::invalid_argument);

  InstanceBuilder not_finite;
  not_finite.add_node(1, {0, 0}, 0).add_node(2, {std::nan(""), 0}, 1).add_node(1, {0, 0}, 0);
  EXPECT_THROW(not_finite.build(), std::invalid_argument);
}

TEST(Solution, FiguresAndComparison) {
  const Instance instance = square(2, 4.0);
  Solution solution;
  solution.routes.push_back({{1, 2}});  // 0 -> (1,0) -> (1,1) -> 0
  solution.routes.push_back({});
  const SolutionFigures f = figures(instance, solution);
  EXPECT_EQ(f.covered, 2);
  EXPECT_NEAR(f.total_distance, 2.0 + std::sqrt(2.0), 1e-12);
  EXPECT_DOUBLE_EQ(f.route_lengths[1], 0.0);
  EXPECT_EQ(without_empty_routes(solution).routes.size(), 1U);

  EXPECT_TRUE(is_better({3, 100.0}, {2, 1.0}));   // score first
  EXPECT_TRUE(is_better({2, 1.0}, {2, 2.0}));     // then distance
  EXPECT_FALSE(is_better({2, 1.0}, {2, 1.0 + 1e-9}));  // float noise is a tie
}

TEST(RangeTolerance, RelativeAndAbsolute) {
  EXPECT_TRUE(fits_range(100.0, 100.0));
  EXPECT_TRUE(fits_range(100.0 + 5e-8, 100.0));
  EXPECT_FALSE(fits_range(100.0 + 1e-6, 100.0));
}

// Issue 18, item 9: 1024 targets of score 2^53 summed to -2^63 (signed overflow) and were "valid".
TEST(Instance, RefusesScoresWhoseTotalIsNotExact) {
  const auto line_of = [](int targets, Score score) {
    InstanceBuilder builder;
    builder.name("line").add_node(0, {0, 0}, 0);
    for (int k = 1; k <= targets; ++k) builder.add_node(k, {static_cast<double>(k), 0}, score);
    builder.add_node(0, {0, 0}, 0).fleet(1, 10.0);
    return builder.build();
  };
  try {
    line_of(1024, kMaxTotalScore);
    FAIL() << "a total of 2^63 was accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("2^53"), std::string::npos) << error.what();
  }
  EXPECT_THROW(line_of(2, kMaxTotalScore / 2 + 1), std::invalid_argument);
  EXPECT_EQ(line_of(2, kMaxTotalScore / 2).total_score(), kMaxTotalScore);
}

// Issue 14: the node cap gave way to a memory limit; an explicit matrix is judged by its 8 n² bytes
// (twice, while it is read), coordinates by a few hundred bytes per node.
TEST(Instance, SizeLimitIsMemory) {
  EXPECT_TRUE(instance_size_problem(16384, true).empty());
  EXPECT_NE(instance_size_problem(20000, true).find("explicit 20000 x 20000 distance matrix need about 6.0 GiB"),
            std::string::npos)
      << instance_size_problem(20000, true);
  EXPECT_TRUE(instance_size_problem(1000000, false).empty());
  EXPECT_FALSE(instance_size_problem(100000000, false).empty());
  InstanceBuilder builder;
  for (int k = 0; k < 20000; ++k) builder.add_node(k, {static_cast<double>(k), 0}, 0);
  const Instance line = builder.fleet(1, 1.0).build();
  EXPECT_FALSE(line.explicit_distances());
  EXPECT_EQ(line.distance(3, 19003), 19000.0);
}

// Coordinate instances compute distances on demand; small ones keep the same values as a table.
// Either way every distance is the rule's, and dense_distances() gives them all.
TEST(Instance, DistancesOnDemandEqualTheTable) {
  for (const int nodes : {50, static_cast<int>(kKeptMatrixNodes) + 50}) {
    InstanceBuilder builder;
    Rng rng(7);
    for (int k = 0; k < nodes; ++k) builder.add_node(k, {rng.uniform() * 100, rng.uniform() * 100}, k == 0 || k + 1 == nodes ? 0 : 1);
    DistanceRule rule;
    rule.metric = CoordinateMetric::att;
    rule.rounding = DistanceRounding::att_up;
    const Instance instance = builder.distance_rule(rule).fleet(1, 1.0).build();
    const DistanceMatrix table = instance.dense_distances();
    for (NodeIndex i = 0; i < nodes; i += 7) {
      for (NodeIndex j = 0; j < nodes; ++j) {
        ASSERT_EQ(instance.distance(i, j), table(i, j));
        if (i != j) {
          ASSERT_EQ(table(i, j), rule.between(instance.coordinates(i), instance.coordinates(j)));
        }
      }
    }
  }
}

// A restriction keeps the fleet, and every kept node's score, source id and distances, for a rule
// on coordinates and for an explicit matrix; it refuses depots and unsorted targets.
TEST(Instance, RestrictedToTargetsKeepsEveryKeptDistance) {
  Rng rng(3);
  InstanceBuilder by_rule;
  for (int k = 0; k < 12; ++k) {
    by_rule.add_node(10 + k, {rng.uniform() * 50, rng.uniform() * 50}, k == 0 || k == 11 ? 0 : k);
  }
  const Instance rule_instance = by_rule.fleet(3, 40.0).build();
  InstanceBuilder by_matrix;
  for (int k = 0; k < 12; ++k) by_matrix.add_node(10 + k, k == 0 || k == 11 ? 0 : k);
  DistanceMatrix matrix = rule_instance.dense_distances();
  matrix(3, 7) += 1.5;  // asymmetric, off any rule
  const Instance matrix_instance = by_matrix.distances(matrix).fleet(3, 40.0).build();
  const std::vector<NodeIndex> targets{2, 3, 7, 10};
  for (const Instance* instance : {&rule_instance, &matrix_instance}) {
    const Instance kept = restricted_to_targets(*instance, targets, "kept");
    EXPECT_EQ(kept.name(), "kept");
    EXPECT_EQ(kept.uavs(), 3);
    EXPECT_EQ(kept.flight_range(), 40.0);
    ASSERT_EQ(kept.num_targets(), 4);
    std::vector<NodeIndex> parent{Instance::start_depot()};
    parent.insert(parent.end(), targets.begin(), targets.end());
    parent.push_back(instance->end_depot());
    for (NodeIndex a = 0; a < kept.num_nodes(); ++a) {
      const NodeIndex pa = parent[static_cast<std::size_t>(a)];
      EXPECT_EQ(kept.score(a), instance->score(pa));
      EXPECT_EQ(kept.source_id(a), instance->source_id(pa));
      for (NodeIndex b = 0; b < kept.num_nodes(); ++b) {
        EXPECT_EQ(kept.distance(a, b), instance->distance(pa, parent[static_cast<std::size_t>(b)]));
      }
    }
  }
  EXPECT_THROW(restricted_to_targets(rule_instance, {3, 2}, "unsorted"), std::invalid_argument);
  EXPECT_THROW(restricted_to_targets(rule_instance, {0, 2}, "depot"), std::invalid_argument);
  EXPECT_THROW(restricted_to_targets(rule_instance, {2, 11}, "end depot"), std::invalid_argument);
}

// A dense matrix is handed out only within its memory limit, with a one-line refusal beyond.
TEST(Instance, DenseDistancesRefuseBeyondTheLimit) {
  InstanceBuilder builder;
  for (int k = 0; k < 17000; ++k) builder.add_node(k, {static_cast<double>(k), 0}, 0);
  const Instance big = builder.fleet(1, 1.0).build();
  try {
    (void)big.dense_distances();
    FAIL() << "a 17000 x 17000 matrix was handed out";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("17000 x 17000 distance matrix"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("--subsample"), std::string::npos) << error.what();
  }
}

TEST(Instance, CoordinatesBeyondTheBoundAreRefused) {
  InstanceBuilder builder;
  builder.add_node(0, {0, 0}, 0).add_node(1, {1e200, 0}, 1).add_node(2, {0, 0}, 0);
  EXPECT_THROW(builder.fleet(1, 1.0).build(), std::invalid_argument);
}

}  // namespace
}  // namespace uavcover
