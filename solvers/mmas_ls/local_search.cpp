#include "solvers/mmas_ls/local_search.h"

#include <utility>
#include <vector>

#include "solvers/flat_index.h"
#include "solvers/mmas_ls/large_instance.h"
#include "solvers/mmas_ls/route_arrays.h"

namespace uavcover::mmas_ls {

namespace {
// A screen that sums a move's change in another order than evaluate() skips only changes above
// −kDistanceTieTolerance by this share of the routes' lengths: rounding moves such sums by about
// 1e-14 of them, so no move that evaluate() finds improving is skipped.
constexpr double kScreenMargin = 1e-9;
}  // namespace

const char* name(Neighbourhood neighbourhood) {
  switch (neighbourhood) {
    case Neighbourhood::two_opt: return TwoOpt(true).name();
    case Neighbourhood::or_opt: return OrOpt(true).name();
    case Neighbourhood::relocate: return Relocate{}.name();
    case Neighbourhood::exchange: return Exchange{}.name();
    case Neighbourhood::two_opt_star: return TwoOptStar{}.name();
    case Neighbourhood::insert: return Insert{}.name();
    case Neighbourhood::replace: return Replace{}.name();
    case Neighbourhood::ejection_insert: return EjectionInsert{}.name();
    case Neighbourhood::drop_and_fill: return DropAndFill{}.name();
    case Neighbourhood::insert_and_shorten: return InsertAndShorten(true, nullptr).name();
  }
  return "?";
}

LocalSearch::LocalSearch(const Instance& instance, int neighbours, const Deadline* deadline)
    : neighbours_(nearest_targets(instance, neighbours)),
      screen_unrouted_(is_large_instance(instance)),
      deadline_(deadline),
      route_shortening_(symmetric_distances(instance), deadline, screen_unrouted_ ? &neighbours_ : nullptr),
      insert_and_shorten_(symmetric_distances(instance), deadline, screen_unrouted_ ? &neighbours_ : nullptr) {}

bool LocalSearch::improve(Plan& plan, Neighbourhood neighbourhood) const {
  bool changed = false;
  switch (neighbourhood) {
    case Neighbourhood::two_opt:
      for (int r = 0; r < plan.num_routes(); ++r) changed |= route_shortening_.two_opt(plan, r);
      return changed;
    case Neighbourhood::or_opt:
      for (int r = 0; r < plan.num_routes(); ++r) changed |= route_shortening_.or_opt(plan, r);
      return changed;
    case Neighbourhood::relocate: return relocate_sweep(plan);
    case Neighbourhood::exchange: return exchange_sweep(plan);
    case Neighbourhood::two_opt_star: return two_opt_star_sweep(plan);
    case Neighbourhood::insert: return insert_sweep(plan);
    case Neighbourhood::replace: return replace_sweep(plan);
    case Neighbourhood::ejection_insert: return ejection_insert_sweep(plan);
    case Neighbourhood::drop_and_fill: return drop_and_fill_sweep(plan);
    case Neighbourhood::insert_and_shorten: return insert_and_shorten_sweep(plan);
  }
  return false;
}

bool LocalSearch::shorten(Plan& plan) const {
  ShortenMemo memo;
  return shorten(plan, memo);
}

bool LocalSearch::shorten(Plan& plan, ShortenMemo& memo) const {
  // Routes (and pairs of routes) that were at a local optimum at some version stay there until
  // they change: remember the versions and skip them. Relocate and exchange are not skipped: their
  // moves are O(1) to evaluate, about what checking the stamps of a target's neighbours would cost.
  const int routes = plan.num_routes();
  constexpr auto kNever = ~0ULL;
  // A route's version after route_shortening_.shorten, which stops at a fixed point: the same
  // call on the same version changes nothing.
  memo.intra_done.resize(static_cast<std::size_t>(routes), kNever);
  // The versions of a pair at which a 2-opt* pass applied nothing. A pass that applied a move is
  // not a fixed point (it does not scan again), so within this call its pair waits for either
  // route to change (pair_done, as the search has always done), and in a later call it is tried.
  memo.pair_idle.resize(flat_size(routes, routes), {kNever, kNever});
  std::vector<std::pair<unsigned long long, unsigned long long>> pair_done(flat_size(routes, routes),
                                                                            {kNever, kNever});
  bool changed = false;
  while (true) {
    if (out_of_time()) return changed;
    bool round = false;
    for (int r = 0; r < routes; ++r) {
      if (memo.intra_done[static_cast<std::size_t>(r)] == plan.version(r)) continue;
      round |= route_shortening_.shorten(plan, r);
      if (!out_of_time()) memo.intra_done[static_cast<std::size_t>(r)] = plan.version(r);
    }
    if (routes > 1) {
      round |= relocate_sweep(plan);
      round |= exchange_sweep(plan);
      for (int ra = 0; ra < routes; ++ra) {
        if (out_of_time()) return changed;
        for (int rb = ra + 1; rb < routes; ++rb) {
          const std::size_t pair = flat_index(ra, rb, routes);
          const std::pair versions{plan.version(ra), plan.version(rb)};
          if (pair_done[pair] == versions || memo.pair_idle[pair] == versions) continue;
          const bool moved = two_opt_star_pair(plan, ra, rb);
          round |= moved;
          pair_done[pair] = {plan.version(ra), plan.version(rb)};
          if (!moved && !out_of_time()) memo.pair_idle[pair] = versions;
        }
      }
    }
    if (!round) return changed;
    changed = true;
  }
}

void LocalSearch::run(Plan& plan) const {
  // Within one run the plan changes only through moves, which bump route versions: what shorten()
  // learnt about a version holds for the rest of the run.
  ShortenMemo memo;
  while (true) {
    shorten(plan, memo);
    if (plan.unrouted().empty() || out_of_time()) return;
    if (insert_sweep(plan)) continue;
    if (ejection_insert_sweep(plan)) continue;
    if (replace_sweep(plan)) continue;
    if (drop_and_fill_sweep(plan)) continue;
    if (insert_and_shorten_sweep(plan)) continue;
    return;
  }
}

namespace {
// Offers every routed target to `try_target` (which applies at most one move for it and says
// whether it did), pass after pass in the same order until the targets have all been offered
// without a move in between; true when anything was applied. Returns between two targets once
// `out_of_time()`.
//
// Ending there rather than at the end of a whole pass without a move only drops tries that would
// repeat: the targets after the last move have already found nothing on that same plan.
template <class OutOfTime, class TryTarget>
bool sweep_routed_targets(const Plan& plan, OutOfTime out_of_time, TryTarget try_target) {
  const std::vector<NodeIndex>& order = plan.reachable();  // fixed: moves change no target's reach
  bool changed = false;
  std::size_t since_move = 0;
  for (std::size_t k = 0; since_move < order.size(); k = k + 1 == order.size() ? 0 : k + 1) {
    if (out_of_time()) return changed;
    const NodeIndex u = order[k];
    if (plan.is_routed(u) && try_target(u)) {
      changed = true;
      since_move = 0;
    } else {
      ++since_move;
    }
  }
  return changed;
}
}  // namespace

// Each routed target tries the first improving move next to one of its nearest targets on
// another route (before or after it), else into an empty route.
bool LocalSearch::relocate_sweep(Plan& plan) const {
  return sweep_routed_targets(plan, [this] { return out_of_time(); }, [&](NodeIndex u) {
    // evaluate()'s change is insertion cost − removal gain; a gap whose change shows no gain is
    // skipped before its range checks (the same arithmetic: the moves applied are unchanged).
    const Distance gain = plan.removal_gain(plan.route_of(u), plan.position_of(u));
    const auto try_move = [&](int rb, int gap) {
      if (plan.insertion_cost(rb, gap, u) - gain >= -kDistanceTieTolerance) return false;
      const Relocate::Move move{plan.route_of(u), plan.position_of(u), rb, gap};
      const auto delta = relocate_.evaluate(plan, move);
      if (delta && improves(*delta)) {
        relocate_.apply(plan, move);
        return true;
      }
      return false;
    };
    for (NodeIndex v : neighbours_[static_cast<std::size_t>(u)]) {
      const int rb = plan.route_of(v);
      if (rb < 0 || rb == plan.route_of(u)) continue;
      if (try_move(rb, plan.position_of(v)) || try_move(rb, plan.position_of(v) + 1)) return true;
    }
    for (int rb = 0; rb < plan.num_routes(); ++rb) {
      if (plan.route_size(rb) == 0 && rb != plan.route_of(u) && try_move(rb, 0)) return true;
    }
    return false;
  });
}

// Each routed target u tries swapping with the route neighbours of its nearest targets w on other
// routes (so that u lands next to w); the first improving swap is applied. The change is
// evaluate()'s arithmetic with u's legs read once, and a swap that shows no gain is skipped before
// evaluate() and its range checks (the moves applied are unchanged).
bool LocalSearch::exchange_sweep(Plan& plan) const {
  return sweep_routed_targets(plan, [this] { return out_of_time(); }, [&](NodeIndex u) {
    const int ra = plan.route_of(u);
    const int ia = plan.position_of(u);
    const NodeIndex pa = plan.node_before(ra, ia);
    const NodeIndex qa = plan.node_after(ra, ia);
    const Distance pa_u = plan.d(pa, u);
    const Distance u_qa = plan.d(u, qa);
    for (NodeIndex w : neighbours_[static_cast<std::size_t>(u)]) {
      const int rb = plan.route_of(w);
      if (rb < 0 || rb == ra) continue;
      for (int offset : {-1, 1}) {
        const int ib = plan.position_of(w) + offset;
        if (ib < 0 || ib >= plan.route_size(rb)) continue;
        const NodeIndex v = plan.route(rb)[static_cast<std::size_t>(ib)];
        const NodeIndex pb = plan.node_before(rb, ib);
        const NodeIndex qb = plan.node_after(rb, ib);
        const Distance change_a = plan.d(pa, v) + plan.d(v, qa) - pa_u - u_qa;
        const Distance change_b = plan.d(pb, u) + plan.d(u, qb) - plan.d(pb, v) - plan.d(v, qb);
        if (!improves(Delta{0, change_a + change_b})) continue;
        const Exchange::Move move{ra, ia, rb, ib};
        const auto delta = exchange_.evaluate(plan, move);
        if (delta && improves(*delta)) {
          exchange_.apply(plan, move);
          return true;
        }
      }
    }
    return false;
  });
}

bool LocalSearch::two_opt_star_sweep(Plan& plan) const {
  bool changed = false;
  bool again = true;
  while (again) {
    again = false;
    for (int ra = 0; ra < plan.num_routes(); ++ra) {
      for (int rb = ra + 1; rb < plan.num_routes(); ++rb) {
        if (out_of_time()) return changed;
        if (two_opt_star_pair(plan, ra, rb)) changed = again = true;
      }
    }
  }
  return changed;
}

// Every pair of cuts of routes ra and rb once, applying each improving tail swap as it is met.
//
// A swap breaks the legs x_a -> y_a and x_b -> y_b at the cuts (read from RouteArrays) and flies
// x_a -> y_b and x_b -> y_a, so its change is the four legs' sum; evaluate() gets the same value
// from the prefix lengths, up to rounding. Cut pairs whose legs gain no more than the tie
// tolerance, with a margin far above that rounding, are skipped before evaluate(): the moves
// applied are unchanged. The two cut pairs that
// leave route a or b without targets are always evaluated (that route's length becomes 0, not
// d(start, end)).
bool LocalSearch::two_opt_star_pair(Plan& plan, int ra, int rb) const {
  if (screen_unrouted_) return two_opt_star_near(plan, ra, rb);
  const Distance skip_above = -kDistanceTieTolerance + kScreenMargin * (1.0 + plan.length(ra) + plan.length(rb));
  // Per thread: one LocalSearch serves every job.
  thread_local RouteArrays route_a;
  thread_local RouteArrays route_b;
  route_a.load(plan, ra);
  route_b.load(plan, rb);
  bool changed = false;
  for (int ia = 0; ia <= plan.route_size(ra); ++ia) {
    if (out_of_time()) return changed;
    for (int ib = 0; ib <= plan.route_size(rb); ++ib) {
      const bool empties_a_or_b = (ia == 0 && ib == plan.route_size(rb)) || (ib == 0 && ia == plan.route_size(ra));
      if (!empties_a_or_b) {
        const auto a = static_cast<std::size_t>(ia);
        const auto b = static_cast<std::size_t>(ib);
        const Distance legs_change = plan.d(route_a.path[a], route_b.path[b + 1]) +
                                     plan.d(route_b.path[b], route_a.path[a + 1]) - route_a.leg[a] - route_b.leg[b];
        if (legs_change >= skip_above) continue;
      }
      const TwoOptStar::Move move{ra, ia, rb, ib};
      const auto delta = two_opt_star_.evaluate(plan, move);
      if (delta && improves(*delta)) {
        two_opt_star_.apply(plan, move);
        changed = true;
        route_a.load(plan, ra);
        route_b.load(plan, rb);
      }
    }
  }
  return changed;
}

// Large instances: all (k_a + 1)(k_b + 1) cuts of two routes of a thousand targets are a million
// evaluations per pair. Only the cuts whose new legs join a node to one of its nearest targets (the
// start depot to a target near it, a target near the end depot to it) are tried, the first
// improving one applied, until none improves.
bool LocalSearch::two_opt_star_near(Plan& plan, int ra, int rb) const {
  const NodeIndex end = plan.instance().end_depot();
  const auto try_cut = [&](int cut_a, int cut_b) {
    const TwoOptStar::Move move{ra, cut_a, rb, cut_b};
    const auto delta = two_opt_star_.evaluate(plan, move);
    if (!delta || !improves(*delta)) return false;
    two_opt_star_.apply(plan, move);
    return true;
  };
  // The cuts that make `from` precede `to`: from on route `own` (or the start depot) and to on the
  // other route (or the end depot).
  const auto joins = [&](NodeIndex from, NodeIndex to) {
    const int from_route = from == Instance::start_depot() ? -1 : plan.route_of(from);
    const int to_route = to == end ? -1 : plan.route_of(to);
    const int from_cut = from_route < 0 ? 0 : plan.position_of(from) + 1;
    if (from_route == ra || (from_route < 0 && to_route == rb)) {
      if (to_route == rb) return try_cut(from_cut, plan.position_of(to));
      if (to_route < 0) return try_cut(from_cut, plan.route_size(rb));
    } else if (from_route == rb || (from_route < 0 && to_route == ra)) {
      if (to_route == ra) return try_cut(plan.position_of(to), from_cut);
      if (to_route < 0) return try_cut(plan.route_size(ra), from_cut);
    }
    return false;
  };
  bool changed = false;
  bool again = true;
  while (again) {
    again = false;
    if (out_of_time()) return changed;
    for (NodeIndex v : neighbours_[static_cast<std::size_t>(Instance::start_depot())]) {
      if (joins(Instance::start_depot(), v)) changed = again = true;
    }
    for (NodeIndex v : neighbours_[static_cast<std::size_t>(end)]) {
      if (plan.is_routed(v) && joins(v, end)) changed = again = true;
    }
    for (int r : {ra, rb}) {
      for (int i = 0; i < plan.route_size(r); ++i) {
        const NodeIndex u = plan.route(r)[static_cast<std::size_t>(i)];
        for (NodeIndex v : neighbours_[static_cast<std::size_t>(u)]) {
          if (plan.is_routed(v) && plan.route_of(v) != r && joins(u, v)) {
            changed = again = true;
            break;  // u's position changed: its next cut comes with the next pass
          }
        }
      }
    }
  }
  return changed;
}

}  // namespace uavcover::mmas_ls
