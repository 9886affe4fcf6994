#include "solvers/mmas_ls/route_shortening.h"

namespace uavcover::mmas_ls {

bool RouteShortening::two_opt(Plan& plan, int r) const {
  if (near_ != nullptr) return two_opt_near(plan, r);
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

// The reversals that make a node adjacent to one of its nearest targets on the same route (the
// start depot to the new first target, the new last target to the end depot included).
bool RouteShortening::two_opt_near(Plan& plan, int r) const {
  const NodeIndex end = plan.instance().end_depot();
  const auto& near = *near_;
  const auto try_reversal = [&](int first, int last) {
    if (first >= last) return false;
    const TwoOpt::Move move{r, first, last};
    const auto delta = two_opt_.evaluate(plan, move);
    if (!delta || !improves(*delta)) return false;
    two_opt_.apply(plan, move);
    return true;
  };
  bool changed = false;
  bool again = true;
  while (again) {
    again = false;
    if (out_of_time()) return changed;
    for (NodeIndex v : near[static_cast<std::size_t>(Instance::start_depot())]) {
      if (plan.route_of(v) == r && try_reversal(0, plan.position_of(v))) changed = again = true;
    }
    for (NodeIndex v : near[static_cast<std::size_t>(end)]) {
      if (plan.route_of(v) == r && try_reversal(plan.position_of(v), plan.route_size(r) - 1)) changed = again = true;
    }
    for (int p = 0; p < plan.route_size(r); ++p) {
      if (out_of_time()) return changed;
      const NodeIndex u = plan.route(r)[static_cast<std::size_t>(p)];
      for (NodeIndex v : near[static_cast<std::size_t>(u)]) {
        if (plan.route_of(v) != r) continue;
        // New leg u-v: reverse what lies between them (u's successor up to v, or v's successor up to u).
        const int q = plan.position_of(v);
        if (q > p ? try_reversal(p + 1, q) : try_reversal(q + 1, p)) {
          changed = again = true;
          break;  // u's neighbours moved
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
        const auto try_gap = [&](int gap) {
          if (gap < 0 || gap > size || (gap >= i && gap <= i + length)) return;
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
        };
        if (near_ == nullptr) {
          for (int gap = 0; gap <= size && !moved; ++gap) try_gap(gap);
        } else {
          // The gaps on either side of the segment ends' nearest targets on this route.
          for (NodeIndex end_node : {first_node, last_node}) {
            for (NodeIndex v : (*near_)[static_cast<std::size_t>(end_node)]) {
              if (moved) break;
              if (plan.route_of(v) != r) continue;
              try_gap(plan.position_of(v));
              if (!moved) try_gap(plan.position_of(v) + 1);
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
