#pragma once
// Shared by the moves that reverse a segment (2-opt, Or-opt reversed).
#include "solvers/routes/plan.h"

namespace uavcover::mmas_ls {

// Change of the inner length of positions first..last of route r when the segment is reversed:
// zero for symmetric distances, O(segment length) otherwise.
inline Distance reversal_change(const routes::Plan& plan, int r, int first, int last) {
  const auto& targets = plan.route(r);
  Distance change = 0.0;
  for (int k = first; k < last; ++k) {
    const NodeIndex a = targets[static_cast<std::size_t>(k)];
    const NodeIndex b = targets[static_cast<std::size_t>(k + 1)];
    change += plan.d(b, a) - plan.d(a, b);
  }
  return change;
}

}  // namespace uavcover::mmas_ls
