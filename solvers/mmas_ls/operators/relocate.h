#pragma once
#include <optional>

#include "solvers/mmas_ls/operators/operator.h"

namespace uavcover::mmas_ls {

// Inter-route relocate: the target at `index` of route `from` moves to gap `gap` of route
// `to` != from. O(1) to evaluate.
class Relocate {
 public:
  struct Move {
    int from = -1;
    int index = -1;
    int to = -1;
    int gap = -1;
  };
  const char* name() const { return "relocate"; }
  std::optional<Delta> evaluate(const Plan& plan, const Move& move) const;
  void apply(Plan& plan, const Move& move) const;
};
static_assert(LocalSearchOperator<Relocate>);

// Inline: the driver evaluates these moves in its innermost loops.
inline std::optional<Delta> Relocate::evaluate(const Plan& plan, const Move& move) const {
  const int ra = move.from;
  const int rb = move.to;
  if (ra < 0 || rb < 0 || ra >= plan.num_routes() || rb >= plan.num_routes() || ra == rb) return std::nullopt;
  if (move.index < 0 || move.index >= plan.route_size(ra)) return std::nullopt;
  if (move.gap < 0 || move.gap > plan.route_size(rb)) return std::nullopt;
  const NodeIndex u = plan.route(ra)[static_cast<std::size_t>(move.index)];
  const Distance added = plan.insertion_cost(rb, move.gap, u);
  if (!plan.fits(plan.length(rb) + added)) return std::nullopt;
  // Taking a target out lengthens its route when the matrix breaks the triangle inequality.
  if (!plan.fits(plan.length(ra) - plan.removal_gain(ra, move.index))) return std::nullopt;
  return Delta{0, added - plan.removal_gain(ra, move.index)};
}

}  // namespace uavcover::mmas_ls
