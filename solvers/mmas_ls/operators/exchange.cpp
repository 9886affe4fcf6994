#include "solvers/mmas_ls/operators/exchange.h"

#include <utility>
#include <vector>

namespace uavcover::mmas_ls {

void Exchange::apply(Plan& plan, const Move& move) const {
  std::vector<NodeIndex> a = plan.route(move.route_a);
  std::vector<NodeIndex> b = plan.route(move.route_b);
  std::swap(a[static_cast<std::size_t>(move.index_a)], b[static_cast<std::size_t>(move.index_b)]);
  plan.assign(move.route_a, std::move(a), move.route_b, std::move(b));
}

}  // namespace uavcover::mmas_ls
