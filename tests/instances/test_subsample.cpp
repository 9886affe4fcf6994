#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <stdexcept>
#include <vector>

#include "fixtures.h"
#include "instances/loader.h"

namespace uavcover {
namespace {

// Ten targets with distinct ids 101..110, scores 1..10, on a line; the base at 0, the end at 11.
Instance line_instance() {
  InstanceBuilder builder;
  builder.name("line").add_node(100, {0, 0}, 0);
  for (int k = 1; k <= 10; ++k) builder.add_node(100 + k, {static_cast<double>(k), 0}, k);
  builder.add_node(111, {11, 0}, 0).fleet(3, 7.5);
  return builder.build();
}

std::vector<SourceId> target_ids(const Instance& instance) {
  std::vector<SourceId> ids;
  for (NodeIndex node = instance.first_target(); node <= instance.last_target(); ++node) {
    ids.push_back(instance.source_id(node));
  }
  return ids;
}

TEST(Subsample, KeepsDepotsFleetAndOrder) {
  const Instance full = line_instance();
  const Instance sample = subsample(full, 4, 7);
  EXPECT_EQ(sample.name(), "line-k4s7");
  EXPECT_EQ(sample.num_targets(), 4);
  EXPECT_EQ(sample.source_id(Instance::start_depot()), 100);
  EXPECT_EQ(sample.source_id(sample.end_depot()), 111);
  EXPECT_EQ(sample.uavs(), 3);
  EXPECT_DOUBLE_EQ(sample.flight_range(), 7.5);
  EXPECT_FALSE(sample.closed_tours());
  const std::vector<SourceId> ids = target_ids(sample);
  EXPECT_TRUE(std::is_sorted(ids.begin(), ids.end()));
  EXPECT_EQ(std::set<SourceId>(ids.begin(), ids.end()).size(), 4U);
  for (NodeIndex node = sample.first_target(); node <= sample.last_target(); ++node) {
    // Each kept target keeps its score, position and distances.
    const NodeIndex original = full.target_with_source_id(sample.source_id(node)).value();
    EXPECT_EQ(sample.score(node), full.score(original));
    EXPECT_DOUBLE_EQ(sample.coordinates(node).x, full.coordinates(original).x);
    EXPECT_DOUBLE_EQ(sample.distance(0, node), full.distance(0, original));
    EXPECT_DOUBLE_EQ(sample.distance(node, sample.end_depot()), full.distance(original, full.end_depot()));
  }
}

TEST(Subsample, SameSeedSameTargetsOtherSeedsOtherTargets) {
  const Instance full = line_instance();
  EXPECT_EQ(target_ids(subsample(full, 5, 42)), target_ids(subsample(full, 5, 42)));
  std::set<std::vector<SourceId>> distinct;
  for (Seed seed = 1; seed <= 20; ++seed) distinct.insert(target_ids(subsample(full, 5, seed)));
  EXPECT_GT(distinct.size(), 10U);  // 252 possible subsets: seeds must not collapse onto a few
}

TEST(Subsample, EveryTargetIsEquallyLikely) {
  const Instance full = line_instance();
  std::vector<int> picked(11, 0);
  constexpr int kDraws = 3000;
  for (Seed seed = 0; seed < kDraws; ++seed) {
    for (const SourceId id : target_ids(subsample(full, 3, seed))) ++picked[static_cast<std::size_t>(id - 100)];
  }
  const double expected = kDraws * 3.0 / 10.0;  // 900
  for (int k = 1; k <= 10; ++k) EXPECT_NEAR(picked[static_cast<std::size_t>(k)], expected, 0.1 * expected) << k;
}

TEST(Subsample, EdgeSizes) {
  const Instance full = line_instance();
  const Instance none = subsample(full, 0, 3);
  EXPECT_EQ(none.num_targets(), 0);
  EXPECT_EQ(none.num_nodes(), 2);
  EXPECT_DOUBLE_EQ(none.distance(0, 1), 11.0);
  EXPECT_DOUBLE_EQ(none.critical_distance(), 0.0);

  const Instance all = subsample(full, 10, 3);
  EXPECT_EQ(target_ids(all), target_ids(full));
  EXPECT_EQ(all.dense_distances(), full.dense_distances());

  EXPECT_THROW(subsample(full, 11, 3), std::invalid_argument);
  EXPECT_THROW(subsample(full, -1, 3), std::invalid_argument);
}

TEST(Subsample, CopiesDistancesRatherThanRecomputingThem) {
  LoadOptions rounded;
  rounded.tsplib_distances = true;
  const Instance full = read_instance_file(testing::fixture("tsplib/euc_tiny.tsp"), rounded).instance;
  const Instance sample = subsample(full, 3, 1);
  EXPECT_EQ(sample.dense_distances(), full.dense_distances());  // nint values, not Euclidean
  EXPECT_TRUE(sample.closed_tours());

  const Instance explicit_full = read_instance_file(testing::fixture("tsplib/explicit_lower_row.tsp"), {}).instance;
  const Instance explicit_sample = subsample(explicit_full, 2, 9);
  EXPECT_FALSE(explicit_sample.has_coordinates());
  for (NodeIndex node = explicit_sample.first_target(); node <= explicit_sample.last_target(); ++node) {
    const NodeIndex original = explicit_full.target_with_source_id(explicit_sample.source_id(node)).value();
    EXPECT_EQ(explicit_sample.distance(0, node), explicit_full.distance(0, original));
  }
}

TEST(Subsample, LoadInstanceTakesTheRangeFromTheSubsample) {
  LoadOptions options;
  options.uavs = 2;
  options.range = "CD";
  options.subsample = 1;
  options.subsample_seed = 5;
  const std::string path = testing::fixture("tsplib/euc_tiny.tsp").string();
  const Instance instance = load_instance(path, options);
  EXPECT_EQ(instance.num_targets(), 1);
  EXPECT_EQ(instance.name(), "euc_tiny-k1s5");
  EXPECT_DOUBLE_EQ(instance.flight_range(), instance.critical_distance());
  const Instance expected = subsample(read_instance_file(path, {}).instance, 1, 5);
  EXPECT_EQ(target_ids(instance), target_ids(expected));

  options.subsample = 4;
  EXPECT_THROW(load_instance(path, options), std::invalid_argument);
  options.subsample = -2;
  EXPECT_THROW(load_instance(path, options), std::invalid_argument);
}

}  // namespace
}  // namespace uavcover
