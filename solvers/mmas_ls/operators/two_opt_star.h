#pragma once
#include <optional>

#include "solvers/mmas_ls/operators/operator.h"

namespace uavcover::mmas_ls {

// Inter-route 2-opt*: route_a keeps its targets before cut_a and takes route_b's from cut_b on;
// route_b keeps its targets before cut_b and takes route_a's from cut_a on (cuts 0..size). O(1) to
// evaluate from the cached prefix distances.
class TwoOptStar {
 public:
  struct Move {
    int route_a = -1;
    int cut_a = -1;
    int route_b = -1;
    int cut_b = -1;
  };
  const char* name() const { return "2-opt*"; }
  std::optional<Delta> evaluate(const Plan& plan, const Move& move) const;
  void apply(Plan& plan, const Move& move) const;
};
static_assert(LocalSearchOperator<TwoOptStar>);

}  // namespace uavcover::mmas_ls
