#pragma once
#include <optional>

#include "solvers/mmas_ls/operators/operator.h"
#include "solvers/mmas_ls/operators/reversal.h"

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

// Inline: the driver evaluates these moves in its innermost loops.
inline std::optional<Delta> TwoOpt::evaluate(const Plan& plan, const Move& move) const {
  const int r = move.route;
  const int i = move.first;
  const int j = move.last;
  if (r < 0 || r >= plan.num_routes() || i < 0 || j <= i || j >= plan.route_size(r)) return std::nullopt;
  const NodeIndex p = plan.node_before(r, i);
  const NodeIndex q = plan.node_after(r, j);
  const NodeIndex a = plan.route(r)[static_cast<std::size_t>(i)];
  const NodeIndex b = plan.route(r)[static_cast<std::size_t>(j)];
  Distance change = plan.d(p, b) + plan.d(a, q) - plan.d(p, a) - plan.d(b, q);
  if (!symmetric_) change += reversal_change(plan, r, i, j);
  if (change > 0.0 && !plan.fits(plan.length(r) + change)) return std::nullopt;
  return Delta{0, change};
}

}  // namespace uavcover::mmas_ls
