#include "solvers/mmas_ls/operators/two_opt_star.h"

#include <utility>
#include <vector>

namespace uavcover::mmas_ls {

void TwoOptStar::apply(Plan& plan, const Move& move) const {
  const auto& a = plan.route(move.route_a);
  const auto& b = plan.route(move.route_b);
  std::vector<NodeIndex> new_a(a.begin(), a.begin() + move.cut_a);
  new_a.insert(new_a.end(), b.begin() + move.cut_b, b.end());
  std::vector<NodeIndex> new_b(b.begin(), b.begin() + move.cut_b);
  new_b.insert(new_b.end(), a.begin() + move.cut_a, a.end());
  plan.assign(move.route_a, std::move(new_a), move.route_b, std::move(new_b));
}

}  // namespace uavcover::mmas_ls
