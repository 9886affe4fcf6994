#include "solvers/mmas_ls/operators/insert.h"

namespace uavcover::mmas_ls {

std::optional<Delta> Insert::evaluate(const Plan& plan, const Move& move) const {
  const int r = move.route;
  const NodeIndex u = move.node;
  if (r < 0 || r >= plan.num_routes() || move.gap < 0 || move.gap > plan.route_size(r)) return std::nullopt;
  if (!plan.instance().is_target(u) || plan.is_routed(u)) return std::nullopt;
  const Distance added = plan.insertion_cost(r, move.gap, u);
  if (!plan.fits(plan.length(r) + added)) return std::nullopt;
  return Delta{plan.instance().score(u), added};
}

void Insert::apply(Plan& plan, const Move& move) const { plan.insert(move.route, move.gap, move.node); }

}  // namespace uavcover::mmas_ls
