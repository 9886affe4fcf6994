#include "solvers/mmas_ls/operators/ejection_insert.h"

#include "solvers/mmas_ls/operators/replace.h"

namespace uavcover::mmas_ls {

std::optional<Delta> EjectionInsert::evaluate(const Plan& plan, const Move& move) const {
  const int ra = move.route;
  const int rb = move.to;
  if (ra < 0 || rb < 0 || ra >= plan.num_routes() || rb >= plan.num_routes() || ra == rb) return std::nullopt;
  if (move.to_gap < 0 || move.to_gap > plan.route_size(rb)) return std::nullopt;
  const auto replaced = Replace{}.evaluate(plan, {move.route, move.index, move.node, move.gap});
  if (!replaced) return std::nullopt;
  const NodeIndex v = plan.route(ra)[static_cast<std::size_t>(move.index)];
  const Distance added = plan.insertion_cost(rb, move.to_gap, v);
  if (!plan.fits(plan.length(rb) + added)) return std::nullopt;
  return Delta{plan.instance().score(move.node), replaced->distance + added};
}

void EjectionInsert::apply(Plan& plan, const Move& move) const {
  const NodeIndex v = plan.route(move.route)[static_cast<std::size_t>(move.index)];
  plan.erase(move.route, move.index);
  plan.insert(move.route, move.gap, move.node);
  plan.insert(move.to, move.to_gap, v);
}

}  // namespace uavcover::mmas_ls
