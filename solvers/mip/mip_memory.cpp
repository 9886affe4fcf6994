#include "solvers/mip/mip_memory.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <vector>

#include "solvers/working_memory.h"

namespace uavcover::mip {

MipMemoryEstimate estimate_mip_memory(const Instance& instance) {
  const std::vector<NodeIndex> reachable = instance.reachable_targets();
  const auto r = static_cast<long long>(reachable.size());
  MipMemoryEstimate estimate;
  estimate.reachable_targets = r;
  // Every pair when there are at most kSide reachable targets; above, every step-th tail and head.
  constexpr long long kSide = 2000;
  const long long step = (r + kSide - 1) / kSide;
  const NodeIndex start = Instance::start_depot();
  const NodeIndex end = instance.end_depot();
  long long tried = 0;
  long long kept = 0;
  for (long long t = 0; t < r; t += step) {
    const NodeIndex a = reachable[static_cast<std::size_t>(t)];
    const Distance out = instance.distance(start, a);
    for (long long u = 0; u < r; u += step) {
      if (u == t) continue;
      const NodeIndex b = reachable[static_cast<std::size_t>(u)];
      ++tried;
      kept += fits_range(out + instance.distance(a, b) + instance.distance(b, end), instance.flight_range()) ? 1 : 0;
    }
  }
  const double pairs = static_cast<double>(r) * static_cast<double>(r - 1);
  estimate.arcs = 2.0 * static_cast<double>(r) + (tried == 0 ? 0.0 : pairs * static_cast<double>(kept) / static_cast<double>(tried));
  const double nodes = instance.num_nodes();
  // The shortest paths are one dense n x n table of doubles; the conflict table one byte per pair.
  estimate.bytes = estimate.arcs * kMipBytesPerArc + 8.0 * nodes * nodes + static_cast<double>(r) * static_cast<double>(r);
  return estimate;
}

void check_mip_memory(const Instance& instance) {
  const MipMemoryEstimate estimate = estimate_mip_memory(instance);
  if (estimate.bytes <= kWorkingMemoryLimitBytes) return;
  char text[400];
  std::snprintf(text, sizeof text,
                "mip would build about %.0f arcs over the %lld reachable targets of '%s' (%d nodes), about %.1f GiB "
                "(%.0f KB per arc in CBC and Clp, and n x n shortest paths), above the %.0f GiB limit of a solver's "
                "working memory: use --subsample or a heuristic (nn, mmas-ls)",
                estimate.arcs, estimate.reachable_targets, instance.name().c_str(), instance.num_nodes(),
                estimate.bytes / double(1ull << 30), kMipBytesPerArc / 1024.0, kWorkingMemoryLimitBytes / double(1ull << 30));
  throw std::invalid_argument(text);
}

}  // namespace uavcover::mip
