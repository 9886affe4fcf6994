#pragma once
// The MIP's memory, estimated from the instance before anything is built, so that an instance
// beyond what CBC can hold is refused in one line instead of swapping the machine to death.
#include "models/instance.h"

namespace uavcover::mip {

// Bytes per arc of the arc model at its peak, fitted to the peak resident memory of `solve
// --solver mip --time-limit 5` on generated instances of 1 600 to 84 000 arcs (docs/mip.md): about
// 1.8 KB per arc (CBC's and Clp's copies of the model, the cuts, the route bound's columns) above a
// 23 MB process; 2 KB leaves some room.
inline constexpr double kMipBytesPerArc = 2048.0;

struct MipMemoryEstimate {
  long long reachable_targets = 0;
  double arcs = 0.0;   // counted exactly up to 2 000 reachable targets, from a grid of pairs above
  double bytes = 0.0;  // the arcs, the dense shortest paths (n x n) and the conflict table
};

// The arcs are the pairs (i, j) of reachable targets with d(s, i) + d(i, j) + d(j, e) within the
// range (as the formulation filters them on a metric instance), plus the depot arcs. O(n) plus at
// most 4 million distance pairs.
MipMemoryEstimate estimate_mip_memory(const Instance& instance);

// Throws std::invalid_argument in one line, with the estimate, the working-memory limit
// (solvers/working_memory.h) and what to use instead, when the estimate is above the limit.
void check_mip_memory(const Instance& instance);

}  // namespace uavcover::mip
