#pragma once
#include <optional>

#include "solvers/mmas_ls/operators/operator.h"

namespace uavcover::mmas_ls {

// Replace the target at (route, index) by the unrouted `node`, put at gap `gap` of the route
// without the removed target (0..size-1). O(1) to evaluate.
class Replace {
 public:
  struct Move {
    int route = -1;
    int index = -1;
    NodeIndex node = -1;
    int gap = -1;
  };
  const char* name() const { return "replace"; }
  std::optional<Delta> evaluate(const Plan& plan, const Move& move) const;
  void apply(Plan& plan, const Move& move) const;
};
static_assert(LocalSearchOperator<Replace>);

}  // namespace uavcover::mmas_ls
