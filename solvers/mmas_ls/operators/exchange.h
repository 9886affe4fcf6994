#pragma once
#include <optional>

#include "solvers/mmas_ls/operators/operator.h"

namespace uavcover::mmas_ls {

// Inter-route exchange: the targets at (route_a, index_a) and (route_b, index_b), route_a !=
// route_b, swap places. O(1) to evaluate.
class Exchange {
 public:
  struct Move {
    int route_a = -1;
    int index_a = -1;
    int route_b = -1;
    int index_b = -1;
  };
  const char* name() const { return "exchange"; }
  std::optional<Delta> evaluate(const Plan& plan, const Move& move) const;
  void apply(Plan& plan, const Move& move) const;
};
static_assert(LocalSearchOperator<Exchange>);

}  // namespace uavcover::mmas_ls
