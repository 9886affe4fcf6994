#include "solvers/mmas_ls/operators/or_opt.h"

#include <algorithm>
#include <utility>
#include <vector>

#include "solvers/mmas_ls/operators/reversal.h"

namespace uavcover::mmas_ls {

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
