#pragma once
#include <optional>

#include "solvers/mmas_ls/operators/operator.h"

namespace uavcover::mmas_ls {

// Inter-route exchange: the targets at (route_a, index_a) and (route_b, index_b), route_a !=
// route_b, swap places. O(1) to evaluate.
class Exchange {
 public:
  struct Move {
    int route_a = -1;
    int index_a = -1;
    int route_b = -1;
    int index_b = -1;
  };
  const char* name() const { return "exchange"; }
  std::optional<Delta> evaluate(const Plan& plan, const Move& move) const;
  void apply(Plan& plan, const Move& move) const;
};
static_assert(LocalSearchOperator<Exchange>);

// Inline: the driver evaluates these moves in its innermost loops.
inline std::optional<Delta> Exchange::evaluate(const Plan& plan, const Move& move) const {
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

}  // namespace uavcover::mmas_ls
