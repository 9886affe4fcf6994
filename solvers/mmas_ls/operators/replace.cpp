#include "solvers/mmas_ls/operators/replace.h"

namespace uavcover::mmas_ls {

std::optional<Delta> Replace::evaluate(const Plan& plan, const Move& move) const {
  const int r = move.route;
  const NodeIndex u = move.node;
  if (r < 0 || r >= plan.num_routes() || move.index < 0 || move.index >= plan.route_size(r)) return std::nullopt;
  if (!plan.instance().is_target(u) || plan.is_routed(u)) return std::nullopt;
  if (move.gap < 0 || move.gap > plan.route_size(r) - 1) return std::nullopt;
  const NodeIndex v = plan.route(r)[static_cast<std::size_t>(move.index)];
  const Distance new_length = plan.length(r) - plan.removal_gain(r, move.index) +
                              routes::insertion_cost_without(plan, r, move.index, move.gap, u);
  if (!plan.fits(new_length)) return std::nullopt;
  return Delta{plan.instance().score(u) - plan.instance().score(v), new_length - plan.length(r)};
}

void Replace::apply(Plan& plan, const Move& move) const {
  plan.erase(move.route, move.index);
  plan.insert(move.route, move.gap, move.node);
}

}  // namespace uavcover::mmas_ls
