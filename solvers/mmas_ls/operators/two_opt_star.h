#pragma once
#include <optional>

#include "solvers/mmas_ls/operators/operator.h"

namespace uavcover::mmas_ls {

// Inter-route 2-opt*: route_a keeps its targets before cut_a and takes route_b's from cut_b on;
// route_b keeps its targets before cut_b and takes route_a's from cut_a on (cuts 0..size). O(1) to
// evaluate from the cached prefix distances.
class TwoOptStar {
 public:
  struct Move {
    int route_a = -1;
    int cut_a = -1;
    int route_b = -1;
    int cut_b = -1;
  };
  const char* name() const { return "2-opt*"; }
  std::optional<Delta> evaluate(const Plan& plan, const Move& move) const;
  void apply(Plan& plan, const Move& move) const;
};
static_assert(LocalSearchOperator<TwoOptStar>);

// Inline: the driver evaluates these moves in its innermost loops.
inline std::optional<Delta> TwoOptStar::evaluate(const Plan& plan, const Move& move) const {
  const int ra = move.route_a;
  const int rb = move.route_b;
  if (ra < 0 || rb < 0 || ra >= plan.num_routes() || rb >= plan.num_routes() || ra == rb) return std::nullopt;
  const int ia = move.cut_a;
  const int ib = move.cut_b;
  const int size_a = plan.route_size(ra);
  const int size_b = plan.route_size(rb);
  if (ia < 0 || ia > size_a || ib < 0 || ib > size_b) return std::nullopt;
  const auto head = [&](int r, int cut) { return cut == 0 ? 0.0 : plan.distance_to(r, cut - 1); };
  const auto tail = [&](int r, int cut, int size) { return cut == size ? 0.0 : plan.distance_from(r, cut); };
  const auto joined = [&](int r_head, int cut_head, int r_tail, int cut_tail, int size_tail) {
    if (cut_head == 0 && cut_tail == size_tail) return 0.0;  // no targets left: the UAV stays home
    return head(r_head, cut_head) +
           plan.d(plan.node_before(r_head, cut_head), plan.node_at_or_end(r_tail, cut_tail)) +
           tail(r_tail, cut_tail, size_tail);
  };
  const Distance new_a = joined(ra, ia, rb, ib, size_b);
  const Distance new_b = joined(rb, ib, ra, ia, size_a);
  if (!plan.fits(new_a) || !plan.fits(new_b)) return std::nullopt;
  return Delta{0, new_a + new_b - plan.length(ra) - plan.length(rb)};
}

}  // namespace uavcover::mmas_ls
