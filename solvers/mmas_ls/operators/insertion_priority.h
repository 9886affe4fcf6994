#pragma once
#include <algorithm>

#include "models/types.h"

namespace uavcover::mmas_ls {

// A target's score per unit of extra length: how the greedy insertions (the insert sweep,
// drop-and-fill's refill) rank candidates.
inline double insertion_priority(Score score, Distance cost) {
  constexpr double kFloor = 1e-9;  // zero-cost insertions (collinear points) rank highest, not inf
  return static_cast<double>(score) / std::max(cost, kFloor);
}

}  // namespace uavcover::mmas_ls
