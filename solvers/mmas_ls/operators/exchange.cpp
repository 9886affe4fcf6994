#include "solvers/mmas_ls/operators/exchange.h"

#include <utility>
#include <vector>

namespace uavcover::mmas_ls {

std::optional<Delta> Exchange::evaluate(const Plan& plan, const Move& move) const {
  const int ra = move.route_a;
  const int rb = move.route_b;
  if (ra < 0 || rb < 0 || ra >= plan.num_routes() || rb >= plan.num_routes() || ra == rb) return std::nullopt;
  if (move.index_a < 0 || move.index_a >= plan.route_size(ra)) return std::nullopt;
  if (move.index_b < 0 || move.index_b >= plan.route_size(rb)) return std::nullopt;
  const NodeIndex u = plan.route(ra)[static_cast<std::size_t>(move.index_a)];
  const NodeIndex v = plan.route(rb)[static_cast<std::size_t>(move.index_b)];
  const NodeIndex pa = plan.node_before(ra, move.index_a);
  const NodeIndex qa = plan.node_after(ra, move.index_a);
  const NodeIndex pb = plan.node_before(rb, move.index_b);
  const NodeIndex qb = plan.node_after(rb, move.index_b);
  const Distance change_a = plan.d(pa, v) + plan.d(v, qa) - plan.d(pa, u) - plan.d(u, qa);
  const Distance change_b = plan.d(pb, u) + plan.d(u, qb) - plan.d(pb, v) - plan.d(v, qb);
  if (!plan.fits(plan.length(ra) + change_a) || !plan.fits(plan.length(rb) + change_b)) return std::nullopt;
  return Delta{0, change_a + change_b};
}

void Exchange::apply(Plan& plan, const Move& move) const {
  std::vector<NodeIndex> a = plan.route(move.route_a);
  std::vector<NodeIndex> b = plan.route(move.route_b);
  std::swap(a[static_cast<std::size_t>(move.index_a)], b[static_cast<std::size_t>(move.index_b)]);
  plan.assign(move.route_a, std::move(a), move.route_b, std::move(b));
}

}  // namespace uavcover::mmas_ls
