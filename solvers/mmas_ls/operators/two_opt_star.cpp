#include "solvers/mmas_ls/operators/two_opt_star.h"

#include <utility>
#include <vector>

namespace uavcover::mmas_ls {

std::optional<Delta> TwoOptStar::evaluate(const Plan& plan, const Move& move) const {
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
