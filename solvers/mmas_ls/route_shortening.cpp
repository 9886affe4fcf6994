#include "solvers/mmas_ls/route_shortening.h"

namespace uavcover::mmas_ls {

bool RouteShortening::two_opt(Plan& plan, int r) const {
  bool changed = false;
  bool again = true;
  while (again) {
    again = false;
    const int size = plan.route_size(r);
    for (int i = 0; i + 1 < size; ++i) {
      if (out_of_time()) return changed;
      for (int j = i + 1; j < size; ++j) {
        const TwoOpt::Move move{r, i, j};
        const auto delta = two_opt_.evaluate(plan, move);
        if (delta && improves(*delta)) {
          two_opt_.apply(plan, move);
          changed = again = true;
        }
      }
    }
  }
  return changed;
}

bool RouteShortening::or_opt(Plan& plan, int r) const {
  bool changed = false;
  bool again = true;
  while (again) {
    again = false;
    for (int length = 1; length <= 3; ++length) {
      for (int i = 0; i + length <= plan.route_size(r); ++i) {
        if (out_of_time()) return changed;
        // Screen every gap with the plain edge arithmetic; evaluate() confirms (and checks range
        // and asymmetric reversals) only the candidates that look improving.
        const auto& targets = plan.route(r);
        const int size = plan.route_size(r);
        const int last = i + length - 1;
        const NodeIndex p = plan.node_before(r, i);
        const NodeIndex q = plan.node_after(r, last);
        const NodeIndex first_node = targets[static_cast<std::size_t>(i)];
        const NodeIndex last_node = targets[static_cast<std::size_t>(last)];
        const Distance removed = plan.d(p, q) - plan.d(p, first_node) - plan.d(last_node, q);
        if (removed >= 0.0) continue;  // taking the segment out saves nothing; no gap can win
        bool moved = false;
        for (int gap = 0; gap <= size && !moved; ++gap) {
          if (gap >= i && gap <= i + length) continue;
          const NodeIndex a = plan.node_before(r, gap);
          const NodeIndex b = plan.node_at_or_end(r, gap);
          const Distance base = removed - plan.d(a, b);
          for (int reversed = 0; reversed < (length > 1 ? 2 : 1); ++reversed) {
            const Distance screen = reversed ? base + plan.d(a, last_node) + plan.d(first_node, b)
                                             : base + plan.d(a, first_node) + plan.d(last_node, b);
            if (screen >= -kDistanceTieTolerance && or_opt_.symmetric()) continue;
            const OrOpt::Move move{r, i, length, gap, reversed != 0};
            const auto delta = or_opt_.evaluate(plan, move);
            if (delta && improves(*delta)) {
              or_opt_.apply(plan, move);
              changed = again = moved = true;
              break;
            }
          }
        }
      }
    }
  }
  return changed;
}

bool RouteShortening::shorten(Plan& plan, int r) const {
  bool changed = false;
  // Not ||: Or-opt runs after every 2-opt sweep, as the search has always done.
  while (two_opt(plan, r) | or_opt(plan, r)) changed = true;
  return changed;
}

}  // namespace uavcover::mmas_ls
