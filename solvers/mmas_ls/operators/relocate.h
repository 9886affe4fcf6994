#pragma once
#include <optional>

#include "solvers/mmas_ls/operators/operator.h"

namespace uavcover::mmas_ls {

// Inter-route relocate: the target at `index` of route `from` moves to gap `gap` of route
// `to` != from. O(1) to evaluate.
class Relocate {
 public:
  struct Move {
    int from = -1;
    int index = -1;
    int to = -1;
    int gap = -1;
  };
  const char* name() const { return "relocate"; }
  std::optional<Delta> evaluate(const Plan& plan, const Move& move) const;
  void apply(Plan& plan, const Move& move) const;
};
static_assert(LocalSearchOperator<Relocate>);

}  // namespace uavcover::mmas_ls
