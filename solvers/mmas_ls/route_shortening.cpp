#include "solvers/mmas_ls/route_shortening.h"

#include <algorithm>
#include <vector>

#include "solvers/mmas_ls/route_arrays.h"

namespace uavcover::mmas_ls {
namespace {

// d(from, to) from `from`'s table row (Instance::distance_row) when the table is kept.
Distance from_row(const Plan& plan, const Distance* row, NodeIndex from, NodeIndex to) {
  return row != nullptr ? row[to] : plan.d(from, to);
}

// Which legs of route r (gap g: path[g] -> path[g + 1]) the route already had, in this direction,
// when it was last certified a local optimum of both sweeps (Plan::shortened). On symmetric
// distances a move's change depends only on its end nodes, and each sweep computes it from them
// in a fixed order. So a 2-opt reversal that breaks two such legs (their targets still in the
// certified order), or an Or-opt move whose segment, its two legs and the gap were all there, was
// on offer at the certificate with the same change, bit for bit, and was turned down: it is
// skipped. The first improving move of a sweep, and so the run, stays the same.
struct CertifiedLegs {
  std::vector<char> old;      // per gap
  std::vector<int> next_new;  // per gap g: the first gap >= g that is not old (size + 1 if none)
  bool in_order = true;       // the certified targets on the route are in their certified order

  void load(const Plan& plan, int r, const RouteArrays& route) {
    // Per thread, indexed by node: the certified successor and position, valid where stamped.
    thread_local std::vector<unsigned> stamp;
    thread_local std::vector<NodeIndex> after;
    thread_local std::vector<int> position;
    thread_local unsigned generation = 0;
    const int size = static_cast<int>(route.path.size()) - 2;
    const std::vector<NodeIndex>& certified = plan.shortened(r);
    old.assign(static_cast<std::size_t>(size) + 1, 0);
    next_new.resize(static_cast<std::size_t>(size) + 2);
    in_order = true;
    if (!certified.empty() && size > 0) {
      const auto nodes = static_cast<std::size_t>(plan.instance().num_nodes());
      if (stamp.size() < nodes || ++generation == 0) {
        stamp.assign(std::max(stamp.size(), nodes), 0);
        after.resize(stamp.size());
        position.resize(stamp.size());
        generation = 1;
      }
      constexpr NodeIndex kEnd = -1;
      for (std::size_t k = 0; k < certified.size(); ++k) {
        const auto x = static_cast<std::size_t>(certified[k]);
        stamp[x] = generation;
        after[x] = k + 1 < certified.size() ? certified[k + 1] : kEnd;
        position[x] = static_cast<int>(k);
      }
      old[0] = certified.front() == route.path[1] ? 1 : 0;
      int previous = -1;
      for (int g = 1; g <= size; ++g) {
        const auto x = static_cast<std::size_t>(route.path[static_cast<std::size_t>(g)]);
        if (stamp[x] != generation) continue;
        const NodeIndex expected = g == size ? kEnd : route.path[static_cast<std::size_t>(g) + 1];
        old[static_cast<std::size_t>(g)] = after[x] == expected ? 1 : 0;
        if (position[x] < previous) in_order = false;
        previous = position[x];
      }
    }
    next_new[static_cast<std::size_t>(size) + 1] = size + 1;
    for (int g = size; g >= 0; --g) {
      const auto k = static_cast<std::size_t>(g);
      next_new[k] = old[k] != 0 ? next_new[k + 1] : g;
    }
  }
};

// The arrays both sweeps read route r from, and (when the sweeps use certificates) its old legs.
struct SweptRoute : RouteArrays {
  CertifiedLegs known;

  void load(const Plan& plan, int r, bool use_certificate) {
    RouteArrays::load(plan, r);
    if (use_certificate) known.load(plan, r, *this);
  }
};

}  // namespace

bool RouteShortening::two_opt(Plan& plan, int r) const {
  if (near_ != nullptr) return two_opt_near(plan, r);
  // On symmetric distances each reversal is screened with two lookups and the two legs it
  // removes, and evaluate() (the same arithmetic, plus the range check) runs only for those that
  // shorten the route. Per thread: one LocalSearch serves every job.
  thread_local SweptRoute route;
  const bool use_certificate = certifies();
  route.load(plan, r, use_certificate);
  bool changed = false;
  bool again = true;
  while (again) {
    again = false;
    const int size = plan.route_size(r);
    for (int i = 0; i + 1 < size; ++i) {
      if (out_of_time()) return changed;
      const NodeIndex* nodes = route.path.data();
      const Distance* legs = route.leg.data();
      const NodeIndex p = nodes[i];  // before position i: no reversal from i on moves it
      NodeIndex a = nodes[i + 1];
      const Distance* from_p = plan.instance().distance_row(p);
      const Distance* from_a = plan.instance().distance_row(a);
      // Leg i was there at the certificate: only reversals that break a new leg j + 1.
      const auto only_new_legs = [&] {
        return use_certificate && route.known.in_order && route.known.old[static_cast<std::size_t>(i)] != 0;
      };
      // One scan, compiled twice: kPlain (symmetric distances, the table kept) screens with array
      // reads alone. Both try the same reversals in the same order.
      const auto scan = [&]<bool kPlain>() {
        bool skip_old = only_new_legs();
        for (int j = i + 1; j < size; ++j) {
          if (kPlain || symmetric_) {
            if (skip_old) {
              j = route.known.next_new[static_cast<std::size_t>(j) + 1] - 1;
              if (j >= size) break;
            }
            const NodeIndex b = nodes[j + 1];
            const NodeIndex q = nodes[j + 2];
            const Distance to_b = kPlain ? from_p[b] : from_row(plan, from_p, p, b);
            const Distance to_q = kPlain ? from_a[q] : from_row(plan, from_a, a, q);
            const Distance change = to_b + to_q - legs[i] - legs[j + 1];
            if (change >= -kDistanceTieTolerance) continue;  // evaluate() would find it no shorter
          }
          const TwoOpt::Move move{r, i, j};
          const auto delta = two_opt_.evaluate(plan, move);
          if (delta && improves(*delta)) {
            two_opt_.apply(plan, move);
            route.load(plan, r, use_certificate);
            nodes = route.path.data();
            legs = route.leg.data();
            a = nodes[i + 1];  // the old last of the reversed stretch
            from_a = plan.instance().distance_row(a);
            skip_old = only_new_legs();
            changed = again = true;
          }
        }
      };
      if (symmetric_ && from_p != nullptr) {
        scan.template operator()<true>();
      } else {
        scan.template operator()<false>();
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
  // The gap scan below is the local search's hottest loop (half of its CPU on routes of 50
  // targets). Per thread: one LocalSearch serves every job.
  thread_local SweptRoute route;
  thread_local std::vector<int> near_gaps;
  const bool use_certificate = certifies();
  route.load(plan, r, use_certificate);
  bool changed = false;
  bool again = true;
  while (again) {
    again = false;
    for (int length = 1; length <= 3; ++length) {
      for (int i = 0; i + length <= plan.route_size(r); ++i) {
        if (out_of_time()) return changed;
        // Screen every gap with the plain edge arithmetic; evaluate() confirms (and checks range
        // and asymmetric reversals) only the candidates that look improving.
        const int size = plan.route_size(r);
        const int last = i + length - 1;
        const NodeIndex* nodes = route.path.data();
        const Distance* legs = route.leg.data();
        const NodeIndex p = nodes[i];
        const NodeIndex q = nodes[last + 2];
        const NodeIndex first_node = nodes[i + 1];
        const NodeIndex last_node = nodes[last + 1];
        const Distance removed = plan.d(p, q) - legs[i] - legs[last + 1];
        if (removed >= 0.0) continue;  // taking the segment out saves nothing; no gap can win
        // The gaps to try, in order: every gap, or (granular) those on either side of the
        // segment ends' nearest targets on this route. One loop over both keeps its body inline.
        int count = size + 1;
        if (near_ != nullptr) {
          near_gaps.clear();
          for (NodeIndex end_node : {first_node, last_node}) {
            for (NodeIndex v : (*near_)[static_cast<std::size_t>(end_node)]) {
              if (plan.route_of(v) != r) continue;
              near_gaps.push_back(plan.position_of(v));
              near_gaps.push_back(plan.position_of(v) + 1);
            }
          }
          count = static_cast<int>(near_gaps.size());
        }
        // The screen runs on symmetric distances only, where d(x, first) is first's row at x (bit
        // for bit: see symmetric_distances), read without the table test of every distance() call.
        const Distance* from_first = plan.instance().distance_row(first_node);
        const Distance* from_last = plan.instance().distance_row(last_node);
        // The segment and its two legs were there at the certificate: only gaps at new legs.
        const bool old_segment = use_certificate && route.known.next_new[static_cast<std::size_t>(i)] > last + 1;
        const auto try_move = [&](int gap, bool reversed) {
          const OrOpt::Move move{r, i, length, gap, reversed};
          const auto delta = or_opt_.evaluate(plan, move);
          if (!delta || !improves(*delta)) return false;
          or_opt_.apply(plan, move);
          route.load(plan, r, use_certificate);
          changed = again = true;
          return true;
        };
        // The screens of one gap, compiled twice: kPlain is the common case (every gap, symmetric
        // distances, the table kept), whose screens are array reads alone, without the tests the
        // general case needs in its innermost loop. Both try the same moves in the same order.
        const auto try_gap = [&]<bool kPlain>(int gap) {
          const auto d_first = [&](NodeIndex x) {
            return kPlain ? from_first[x] : from_row(plan, from_first, first_node, x);
          };
          const auto d_last = [&](NodeIndex x) {
            return kPlain ? from_last[x] : from_row(plan, from_last, last_node, x);
          };
          const bool screened = kPlain || symmetric_;
          const NodeIndex a = nodes[gap];
          const NodeIndex b = nodes[gap + 1];
          const Distance base = removed - legs[gap];
          if ((!screened || base + d_first(a) + d_last(b) < -kDistanceTieTolerance) && try_move(gap, false)) {
            return true;
          }
          return length > 1 && (!screened || base + d_last(a) + d_first(b) < -kDistanceTieTolerance) &&
                 try_move(gap, true);
        };
        if (near_ == nullptr && symmetric_ && from_first != nullptr && from_last != nullptr) {
          // The gaps before the segment, then those after it: no test of each gap against it.
          const auto scan_gaps = [&](int from, int to) {
            for (int gap = from; gap <= to; ++gap) {
              if (old_segment) {
                gap = route.known.next_new[static_cast<std::size_t>(gap)];
                if (gap > to) break;
              }
              if (try_gap.template operator()<true>(gap)) return true;
            }
            return false;
          };
          if (!scan_gaps(0, i - 1)) scan_gaps(i + length + 1, size);
        } else {
          for (int c = 0; c < count; ++c) {
            if (old_segment) {
              c = route.known.next_new[static_cast<std::size_t>(c)];
              if (c >= count) break;
            }
            const int gap = near_ == nullptr ? c : near_gaps[static_cast<std::size_t>(c)];
            if (gap < 0 || gap > size || (gap >= i && gap <= i + length)) continue;
            if (try_gap.template operator()<false>(gap)) break;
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
  // Both sweeps just found nothing on this route, unless they were cut short.
  if (certifies() && !out_of_time()) plan.mark_shortened(r);
  return changed;
}

}  // namespace uavcover::mmas_ls
