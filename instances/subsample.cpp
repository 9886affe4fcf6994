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

  return restricted_to_targets(instance, pool,
                               instance.name() + "-k" + std::to_string(count) + "s" + std::to_string(seed));
}

}  // namespace uavcover
