#pragma once
#include <optional>

#include "solvers/mmas_ls/operators/operator.h"

namespace uavcover::mmas_ls {

// Intra-route Or-opt: the segment of `length` (1..3) targets at `first` moves to gap `gap` of the
// same route (a gap of the original route outside the segment), reversed or not. O(1) to evaluate
// (plus the segment for a reversal on asymmetric distances).
class OrOpt {
 public:
  struct Move {
    int route = -1;
    int first = -1;
    int length = 1;
    int gap = -1;
    bool reversed = false;
  };
  explicit OrOpt(bool symmetric) : symmetric_(symmetric) {}
  const char* name() const { return "or-opt"; }
  bool symmetric() const { return symmetric_; }
  std::optional<Delta> evaluate(const Plan& plan, const Move& move) const;
  void apply(Plan& plan, const Move& move) const;

 private:
  bool symmetric_;
};
static_assert(LocalSearchOperator<OrOpt>);

}  // namespace uavcover::mmas_ls
