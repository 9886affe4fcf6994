#include "solvers/mmas_ls/operators/or_opt.h"

#include <algorithm>
#include <utility>
#include <vector>

#include "solvers/mmas_ls/operators/reversal.h"

namespace uavcover::mmas_ls {

std::optional<Delta> OrOpt::evaluate(const Plan& plan, const Move& move) const {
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

void OrOpt::apply(Plan& plan, const Move& move) const {
  const auto& targets = plan.route(move.route);
  const auto begin = targets.begin() + move.first;
  std::vector<NodeIndex> segment(begin, begin + move.length);
  if (move.reversed) std::reverse(segment.begin(), segment.end());
  std::vector<NodeIndex> rest(targets.begin(), begin);
  rest.insert(rest.end(), begin + move.length, targets.end());
  const int at = move.gap < move.first ? move.gap : move.gap - move.length;
  rest.insert(rest.begin() + at, segment.begin(), segment.end());
  plan.assign(move.route, std::move(rest));
}

}  // namespace uavcover::mmas_ls
