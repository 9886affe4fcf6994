#pragma once
#include <optional>

#include "solvers/mmas_ls/operators/operator.h"

namespace uavcover::mmas_ls {

// Insert the unrouted `node` into gap `gap` of `route`. O(1) to evaluate.
class Insert {
 public:
  struct Move {
    NodeIndex node = -1;
    int route = -1;
    int gap = -1;
  };
  const char* name() const { return "insert"; }
  std::optional<Delta> evaluate(const Plan& plan, const Move& move) const;
  void apply(Plan& plan, const Move& move) const;
};
static_assert(LocalSearchOperator<Insert>);

}  // namespace uavcover::mmas_ls
