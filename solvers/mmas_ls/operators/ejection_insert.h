#pragma once
#include <optional>

#include "solvers/mmas_ls/operators/operator.h"

namespace uavcover::mmas_ls {

// Make room and insert: the unrouted `node` goes into `route` at gap `gap` of the route without its
// target at `index`; that target moves to gap `to_gap` of route `to` != route. Always a score gain
// of score(node): the two-step ejection chain that Insert alone cannot see when no route has the
// range left for the newcomer. O(1) to evaluate.
class EjectionInsert {
 public:
  struct Move {
    int route = -1;
    int index = -1;
    NodeIndex node = -1;
    int gap = -1;
    int to = -1;
    int to_gap = -1;
  };
  const char* name() const { return "ejection-insert"; }
  std::optional<Delta> evaluate(const Plan& plan, const Move& move) const;
  void apply(Plan& plan, const Move& move) const;
};
static_assert(LocalSearchOperator<EjectionInsert>);

}  // namespace uavcover::mmas_ls
