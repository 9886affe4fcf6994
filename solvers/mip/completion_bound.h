#pragma once
// What route pricing and route enumeration share: bounds on the reduced profit a partial path can
// still collect, and the lengths of the arcs that close a route.
#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "solvers/deadline.h"
#include "solvers/mip/top_formulation.h"

namespace uavcover::mip {

// An upper bound on the reduced profit a path can still collect with a given length left. A path
// through targets u_1..u_k has length >= Σ c(u_i), c(u) = (shortest arc into u + shortest arc out
// of u) / 2, as every arc is shared by its two ends: so the fractional knapsack over the targets of
// positive profit, with weights c, bounds it (in O(log K) per label, from prefix sums).
class CompletionBound {
 public:
  CompletionBound(const TopFormulation& f, const std::vector<double>& profit, const std::vector<char>& candidate) {
    const int end = f.end_node();
    std::vector<Distance> shortest_in(static_cast<std::size_t>(end + 1), std::numeric_limits<Distance>::infinity());
    std::vector<Distance> shortest_out(static_cast<std::size_t>(end + 1), std::numeric_limits<Distance>::infinity());
    for (const Arc& arc : f.arcs) {
      shortest_out[static_cast<std::size_t>(arc.tail)] = std::min(shortest_out[static_cast<std::size_t>(arc.tail)], arc.length);
      shortest_in[static_cast<std::size_t>(arc.head)] = std::min(shortest_in[static_cast<std::size_t>(arc.head)], arc.length);
    }
    std::vector<std::pair<double, double>> items;  // (weight, profit)
    for (int t = 1; t <= f.num_targets(); ++t) {
      const double p = profit[static_cast<std::size_t>(t)];
      if (!candidate[static_cast<std::size_t>(t)] || p <= 0.0) continue;
      const double weight = 0.5 * (shortest_in[static_cast<std::size_t>(t)] + shortest_out[static_cast<std::size_t>(t)]);
      if (!std::isfinite(weight)) continue;  // no route passes through it
      if (weight <= 0.0) {
        free_profit_ += p;
      } else {
        items.emplace_back(weight, p);
      }
    }
    std::sort(items.begin(), items.end(), [](const auto& a, const auto& b) { return a.second * b.first > b.second * a.first; });
    weight_prefix_.push_back(0.0);
    profit_prefix_.push_back(0.0);
    for (const auto& [weight, p] : items) {
      weight_prefix_.push_back(weight_prefix_.back() + weight);
      profit_prefix_.push_back(profit_prefix_.back() + p);
      ratio_.push_back(p / weight);
    }
  }

  double operator()(Distance left) const {
    if (left <= 0.0) return free_profit_;
    const auto whole = static_cast<std::size_t>(
        std::upper_bound(weight_prefix_.begin(), weight_prefix_.end(), left) - weight_prefix_.begin() - 1);
    double value = free_profit_ + profit_prefix_[whole];
    if (whole < ratio_.size()) value += (left - weight_prefix_[whole]) * ratio_[whole];
    return value;
  }

 private:
  double free_profit_ = 0.0;
  std::vector<double> weight_prefix_;
  std::vector<double> profit_prefix_;
  std::vector<double> ratio_;
};


// Which way a partial path grows: from the start depot (it still has to reach the end) or back
// from the end depot (it still has to be reached from the start).
enum class PathSide { from_start, to_end };

// The formulation seen from one side: the depot a path grows from, the one it still has to reach,
// the arcs it grows along (out of its node from the start, into it back from the end) and the
// shortest way from a node to the depot still to reach.
struct PathDirection {
  PathDirection(const TopFormulation& f, PathSide side)
      : forward(side == PathSide::from_start),
        depot(forward ? 0 : f.end_node()),
        other_depot(forward ? f.end_node() : 0),
        arcs_on(forward ? f.arcs_out : f.arcs_in),
        to_other_depot(forward ? f.to_end : f.from_start) {}
  // The node a path reaches over `arc`.
  int next(const Arc& arc) const { return forward ? arc.head : arc.tail; }

  bool forward;
  int depot;
  int other_depot;
  const std::vector<std::vector<int>>& arcs_on;
  const std::vector<Distance>& to_other_depot;
};

// A second, usually much tighter, bound: the best reduced profit over *all* walks between a node
// and the depot the path still has to reach, within the length left, elementary or not, by
// dynamic programming over the length in B buckets of width Δ. Arc lengths are rounded down to
// whole buckets and the length left too, so every real completion fits its rounded budget and the
// value is an upper bound. A walk may revisit targets, so it relaxes the routes. Arcs shorter than
// Δ would give free cycles: Δ is the shortest arc between targets (at least FR / max_buckets), and
// a zero-bucket cycle that keeps gaining switches the bound off (infinite) rather than loop.
//
// With `two_cycle_free` the walks never turn straight back (i → j → i): the DP keeps per node and
// bucket the best value and the best one whose first step goes elsewhere (Christofides, Mingozzi
// and Toth's q-paths without 2-cycles), and a query may name the node the path came from. That
// still relaxes every elementary path, but not the ng-paths pricing grows (one may turn back to a
// target outside the neighbourhood it is in), so only route enumeration asks for it.
//
// With `visitable` (per local node) the walks visit only the targets it marks: the paths it bounds
// may visit no others.
class WalkBound {
 public:
  // Building it costs O(buckets × arcs) (2048 × a million arcs on 1 000 nodes): past `deadline`
  // (may be null) it gives up and is switched off, which prunes nothing and so stays valid.
  WalkBound(const TopFormulation& f, const std::vector<double>& profit, PathSide side = PathSide::from_start,
            int max_buckets = 2048, const Deadline* deadline = nullptr, bool two_cycle_free = false,
            const std::vector<char>* visitable = nullptr)
      : nodes_(f.end_node() + 1), two_cycle_free_(two_cycle_free) {
    Distance shortest = std::numeric_limits<Distance>::infinity();
    for (const Arc& arc : f.arcs) {
      if (f.is_target(arc.tail) && f.is_target(arc.head) && arc.length > 0.0) shortest = std::min(shortest, arc.length);
    }
    const Distance range = f.range_limit;
    width_ = std::isfinite(shortest) ? std::max(shortest, range / max_buckets) : std::max(range, 1e-9);
    buckets_ = static_cast<int>(std::floor(range / width_)) + 1;
    const std::size_t cells = static_cast<std::size_t>(nodes_) * static_cast<std::size_t>(buckets_);
    best_.assign(cells, kNone);
    if (two_cycle_free_) {
      first_step_.assign(cells, -1);
      other_.assign(cells, kNone);
    }
    std::vector<int> rounded(f.arcs.size());
    for (std::size_t a = 0; a < f.arcs.size(); ++a) rounded[a] = static_cast<int>(std::floor(f.arcs[a].length / width_));
    // The walk continues from v over its arcs out (towards the end) or in (back to the start).
    const PathDirection direction(f, side);
    const int goal = direction.other_depot;
    // The arcs a walk may take, per node; whether one of them stays within a bucket (into a
    // target): only then can a bucket's values depend on each other and need more than one pass.
    std::vector<std::vector<int>> arcs_on(static_cast<std::size_t>(nodes_));
    bool same_bucket_steps = false;
    const auto barred = [&](int u) {
      return visitable != nullptr && f.is_target(u) && !(*visitable)[static_cast<std::size_t>(u)];
    };
    for (int v = 0; v < nodes_; ++v) {
      if (v == goal || barred(v)) continue;
      for (int a : direction.arcs_on[static_cast<std::size_t>(v)]) {
        const int next = direction.next(f.arcs[static_cast<std::size_t>(a)]);
        if (next != goal && barred(next)) continue;
        arcs_on[static_cast<std::size_t>(v)].push_back(a);
        same_bucket_steps = same_bucket_steps || (next != goal && rounded[static_cast<std::size_t>(a)] == 0);
      }
    }
    for (int b = 0; b < buckets_; ++b) {
      // Within a bucket, zero-length arcs chain: relax until nothing changes (a gaining cycle of
      // them would never stop, so after `nodes` passes the bound gives up).
      for (int pass = 0;; ++pass) {
        if (deadline != nullptr && deadline->expired()) {
          usable_ = false;
          return;
        }
        bool changed = false;
        for (int v = 0; v < nodes_; ++v) {
          if (v == goal) continue;
          // The best value and its first step; the best value with another first step.
          double value = kNone;
          int step = -1;
          double other = kNone;
          for (int a : arcs_on[static_cast<std::size_t>(v)]) {
            const int left = b - rounded[static_cast<std::size_t>(a)];
            if (left < 0) continue;
            const Arc& arc = f.arcs[static_cast<std::size_t>(a)];
            const int next = direction.next(arc);
            double candidate = kNone;
            if (next == goal) {
              candidate = 0.0;
            } else {
              const double rest = at(next, left, v);
              if (rest > kNone) candidate = profit[static_cast<std::size_t>(next)] + rest;
            }
            if (candidate > value) {
              if (step != next) other = value;
              value = candidate;
              step = next;
            } else if (next != step && candidate > other) {
              other = candidate;
            }
          }
          const std::size_t cell = cell_of(v, b);
          if (value > best_[cell] + 1e-12) {
            best_[cell] = value;
            changed = true;
          }
          if (two_cycle_free_) {
            if (step != first_step_[cell]) {
              first_step_[cell] = step;
              changed = true;
            }
            if (other > other_[cell] + 1e-12) {
              other_[cell] = other;
              changed = true;
            }
          }
        }
        if (!changed || !same_bucket_steps) break;
        if (pass > nodes_) {
          usable_ = false;
          return;
        }
      }
    }
  }

  // Upper bound on the reduced profit still to collect beyond `node` (its own profit excluded)
  // with `left` length to fly (-infinity: the depot cannot be reached; +infinity when the bound
  // is switched off). With two_cycle_free, a walk from `node` never steps straight to `from` (the
  // node the path came from; -1: none).
  double operator()(int node, Distance left, int from = -1) const {
    if (!usable_) return std::numeric_limits<double>::infinity();
    if (left < 0.0) return -std::numeric_limits<double>::infinity();
    const int b = std::min(buckets_ - 1, static_cast<int>(std::floor(left / width_)));
    return at(node, b, from);
  }

 private:
  static constexpr double kNone = -std::numeric_limits<double>::infinity();

  std::size_t cell_of(int node, int b) const {
    return static_cast<std::size_t>(node) * static_cast<std::size_t>(buckets_) + static_cast<std::size_t>(b);
  }
  double at(int node, int b, int from) const {
    const std::size_t cell = cell_of(node, b);
    if (two_cycle_free_ && from >= 0 && first_step_[cell] == from) return other_[cell];
    return best_[cell];
  }

  int nodes_;
  bool two_cycle_free_;
  Distance width_ = 1.0;
  int buckets_ = 1;
  bool usable_ = true;
  std::vector<double> best_;
  std::vector<int> first_step_;  // two_cycle_free: the first step of best_'s walk (-1: none)
  std::vector<double> other_;    // two_cycle_free: the best walk whose first step is another node
};

// The smaller of the two bounds above, for a path at `node` that has flown `flown` (from the start
// depot, or to the end depot for a path growing backwards).
class ProspectBound {
 public:
  ProspectBound(const TopFormulation& f, const std::vector<double>& profit, const std::vector<char>& candidate,
                PathSide side = PathSide::from_start, const Deadline* deadline = nullptr, bool two_cycle_free = false)
      : range_limit_(f.range_limit),
        knapsack_(f, profit, candidate),
        walk_(f, profit, side, 2048, deadline, two_cycle_free, &candidate) {}
  // `from`: the node the path came from, which a two-cycle-free walk does not step back to.
  double operator()(int node, Distance flown, int from = -1) const {
    const Distance left = range_limit_ - flown;
    return std::min(knapsack_(left), walk_(node, left, from));
  }

 private:
  Distance range_limit_;
  CompletionBound knapsack_;
  WalkBound walk_;
};

// The targets, in flying order, of a path grown from the start joined to one grown back from the
// end (none when `to_end` < 0). Each path is a chain of `parent` indices back to its depot, the
// entry at index 0.
template <class Path>
std::vector<int> joined_route(const std::vector<Path>& starts, int from_start, const std::vector<Path>& ends, int to_end) {
  std::vector<int> route;
  for (int at = from_start; at > 0; at = starts[static_cast<std::size_t>(at)].parent) {
    route.push_back(starts[static_cast<std::size_t>(at)].node);
  }
  std::reverse(route.begin(), route.end());
  for (int at = to_end; at > 0; at = ends[static_cast<std::size_t>(at)].parent) {
    route.push_back(ends[static_cast<std::size_t>(at)].node);
  }
  return route;
}

// Per local node, the length of its arc into the end depot (+infinity: none).
inline std::vector<Distance> closing_lengths(const TopFormulation& f) {
  std::vector<Distance> closing(static_cast<std::size_t>(f.end_node() + 1), std::numeric_limits<Distance>::infinity());
  for (int arc : f.arcs_in[static_cast<std::size_t>(f.end_node())]) {
    closing[static_cast<std::size_t>(f.arcs[static_cast<std::size_t>(arc)].tail)] = f.arcs[static_cast<std::size_t>(arc)].length;
  }
  return closing;
}

}  // namespace uavcover::mip
