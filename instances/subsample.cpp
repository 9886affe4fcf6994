// Random subsets of an instance's targets, reproducible from (count, seed) on every platform.
#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

#include "instances/loader.h"
#include "models/random.h"

namespace uavcover {

Instance subsample(const Instance& instance, int count, Seed seed) {
  const int targets = instance.num_targets();
  if (count < 0 || count > targets) {
    throw std::invalid_argument("subsample size must be in [0, " + std::to_string(targets) + "] for " +
                                instance.name() + ", got " + std::to_string(count));
  }
  // Partial Fisher-Yates: the first `count` slots end up a uniform sample without replacement.
  // Rng::below is defined bit for bit, so the draw is the same everywhere.
  std::vector<NodeIndex> pool(static_cast<std::size_t>(targets));
  std::iota(pool.begin(), pool.end(), instance.first_target());
  Rng rng(seed);
  for (int slot = 0; slot < count; ++slot) {
    const auto pick = slot + static_cast<int>(rng.below(static_cast<std::uint64_t>(targets - slot)));
    std::swap(pool[static_cast<std::size_t>(slot)], pool[static_cast<std::size_t>(pick)]);
  }
  pool.resize(static_cast<std::size_t>(count));
  std::sort(pool.begin(), pool.end());

  std::vector<NodeIndex> kept{Instance::start_depot()};
  kept.insert(kept.end(), pool.begin(), pool.end());
  kept.push_back(instance.end_depot());

  InstanceBuilder builder;
  builder.name(instance.name() + "-k" + std::to_string(count) + "s" + std::to_string(seed))
      .source_path(instance.source_path())
      .format(instance.format())
      .fleet(instance.uavs(), instance.flight_range())
      .closed_tours(instance.closed_tours());
  for (const NodeIndex node : kept) {
    if (instance.has_coordinates()) {
      builder.add_node(instance.source_id(node), instance.coordinates(node), instance.score(node));
    } else {
      builder.add_node(instance.source_id(node), instance.score(node));
    }
  }
  if (instance.explicit_distances()) {
    // Distances are copied from the matrix, so rounded and explicit distances survive.
    const auto n = static_cast<Eigen::Index>(kept.size());
    DistanceMatrix distances(n, n);
    for (Eigen::Index i = 0; i < n; ++i) {
      for (Eigen::Index j = 0; j < n; ++j) {
        distances(i, j) = instance.distance(kept[static_cast<std::size_t>(i)], kept[static_cast<std::size_t>(j)]);
      }
    }
    builder.distances(std::move(distances));
  } else {
    // The same rule on the same coordinates gives the same distances (the depots stay first and last).
    builder.distance_rule(instance.distance_rule());
  }
  return std::move(builder).build();
}

}  // namespace uavcover
