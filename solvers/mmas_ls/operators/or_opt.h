#pragma once
#include <optional>
#include <utility>

#include "solvers/mmas_ls/operators/operator.h"
#include "solvers/mmas_ls/operators/reversal.h"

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

// Inline: the driver evaluates these moves in its innermost loops.
inline std::optional<Delta> OrOpt::evaluate(const Plan& plan, const Move& move) const {
  const int r = move.route;
  const int i = move.first;
  const int length = move.length;
  const int gap = move.gap;
  if (r < 0 || r >= plan.num_routes()) return std::nullopt;
  const int size = plan.route_size(r);
  if (length < 1 || i < 0 || i + length > size || gap < 0 || gap > size) return std::nullopt;
  if (gap >= i && gap <= i + length) return std::nullopt;  // inside the segment or where it is
  const int last = i + length - 1;
  const NodeIndex p = plan.node_before(r, i);
  const NodeIndex q = plan.node_after(r, last);
  NodeIndex first_node = plan.route(r)[static_cast<std::size_t>(i)];
  NodeIndex last_node = plan.route(r)[static_cast<std::size_t>(last)];
  Distance change = 0.0;
  if (move.reversed) {
    std::swap(first_node, last_node);
    if (!symmetric_) change += reversal_change(plan, r, i, last);
  }
  const NodeIndex a = plan.node_before(r, gap);
  const NodeIndex b = plan.node_at_or_end(r, gap);
  change += plan.d(p, q) - plan.d(p, plan.route(r)[static_cast<std::size_t>(i)]) -
            plan.d(plan.route(r)[static_cast<std::size_t>(last)], q) + plan.d(a, first_node) +
            plan.d(last_node, b) - plan.d(a, b);
  if (change > 0.0 && !plan.fits(plan.length(r) + change)) return std::nullopt;
  return Delta{0, change};
}

}  // namespace uavcover::mmas_ls
