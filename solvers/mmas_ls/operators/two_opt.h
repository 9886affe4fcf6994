#pragma once
#include <optional>

#include "solvers/mmas_ls/operators/operator.h"

namespace uavcover::mmas_ls {

// Intra-route 2-opt: reverse positions first..last (first < last) of one route. O(1) to evaluate
// on symmetric distances, O(last - first) otherwise.
class TwoOpt {
 public:
  struct Move {
    int route = -1;
    int first = -1;
    int last = -1;
  };
  explicit TwoOpt(bool symmetric) : symmetric_(symmetric) {}
  const char* name() const { return "2-opt"; }
  std::optional<Delta> evaluate(const Plan& plan, const Move& move) const;
  void apply(Plan& plan, const Move& move) const;

 private:
  bool symmetric_;
};
static_assert(LocalSearchOperator<TwoOpt>);

}  // namespace uavcover::mmas_ls
