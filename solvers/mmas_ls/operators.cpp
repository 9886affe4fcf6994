#include "solvers/mmas_ls/operators.h"

#include <algorithm>
#include <limits>

#include "solvers/flat_index.h"

namespace uavcover::mmas_ls {

namespace {

// Change of the inner length of positions first..last of route r when the segment is reversed:
// zero for symmetric distances.
Distance reversal_change(const Plan& plan, int r, int first, int last) {
  const auto& targets = plan.route(r);
  Distance change = 0.0;
  for (int k = first; k < last; ++k) {
    const NodeIndex a = targets[static_cast<std::size_t>(k)];
    const NodeIndex b = targets[static_cast<std::size_t>(k + 1)];
    change += plan.d(b, a) - plan.d(a, b);
  }
  return change;
}

// A target's score per unit of extra length: how greedy insertion ranks candidates.
double insertion_priority(Score score, Distance cost) {
  constexpr double kFloor = 1e-9;  // zero-cost insertions (collinear points) rank highest, not inf
  return static_cast<double>(score) / std::max(cost, kFloor);
}

// Cheapest insertion cost of `node` over all gaps of route r.
Distance cheapest_insertion(const Plan& plan, int r, NodeIndex node) {
  Distance best = std::numeric_limits<Distance>::infinity();
  for (int gap = 0; gap <= plan.route_size(r); ++gap)
    best = std::min(best, plan.insertion_cost(r, gap, node));
  return best;
}

// A lower bound on the cost of inserting `node` into route r once the target at `index` is gone:
// the gaps that survive the removal cost at least `cheapest` (the full route's cheapest), the one
// new gap is computed exactly.
Distance insertion_bound_without(const Plan& plan, int r, int index, NodeIndex node, Distance cheapest) {
  if (plan.route_size(r) == 1) return plan.instance().round_trip(node);
  const NodeIndex a = plan.node_before(r, index);
  const NodeIndex b = plan.node_after(r, index);
  return std::min(cheapest, plan.d(a, node) + plan.d(node, b) - plan.d(a, b));
}

// Per route, the cheapest insertion cost of each unrouted target (recomputed per route on demand).
class CheapestInsertions {
 public:
  explicit CheapestInsertions(const Plan& plan)
      : routes_(plan.num_routes()),
        costs_(flat_size(plan.instance().num_nodes(), plan.num_routes())),
        fresh_(static_cast<std::size_t>(plan.num_routes()), 0) {}
  Distance get(const Plan& plan, int r, NodeIndex node) {
    if (!fresh_[static_cast<std::size_t>(r)]) {
      for (NodeIndex u : plan.unrouted()) costs_[slot(u, r)] = cheapest_insertion(plan, r, u);
      fresh_[static_cast<std::size_t>(r)] = 1;
    }
    return costs_[slot(node, r)];
  }
  void invalidate(int r) { fresh_[static_cast<std::size_t>(r)] = 0; }
  void invalidate_all() { std::fill(fresh_.begin(), fresh_.end(), 0); }

 private:
  std::size_t slot(NodeIndex node, int r) const { return flat_index(node, r, routes_); }
  int routes_;
  std::vector<Distance> costs_;
  std::vector<char> fresh_;
};

}  // namespace

bool improves(const Delta& delta) {
  if (delta.score != 0) return delta.score > 0;
  return delta.distance < -kDistanceTieTolerance;
}

bool preferred(const Delta& a, const Delta& b) {
  return is_better(Objective{a.score, a.distance}, Objective{b.score, b.distance});
}

NeighbourLists nearest_targets(const Instance& instance, int count) {
  NeighbourLists lists(static_cast<std::size_t>(instance.num_nodes()));
  std::vector<NodeIndex> targets;
  for (NodeIndex t = instance.first_target(); t <= instance.last_target(); ++t) targets.push_back(t);
  for (NodeIndex node = 0; node < instance.num_nodes(); ++node) {
    std::vector<NodeIndex> others;
    for (NodeIndex t : targets) {
      if (t != node) others.push_back(t);
    }
    const auto keep = std::min<std::size_t>(static_cast<std::size_t>(std::max(count, 0)), others.size());
    std::partial_sort(others.begin(), others.begin() + static_cast<std::ptrdiff_t>(keep), others.end(),
                      [&](NodeIndex a, NodeIndex b) {
                        const Distance da = instance.distance(node, a);
                        const Distance db = instance.distance(node, b);
                        return da != db ? da < db : a < b;
                      });
    others.resize(keep);
    lists[static_cast<std::size_t>(node)] = std::move(others);
  }
  return lists;
}

bool symmetric_distances(const Instance& instance) {
  const DistanceMatrix matrix = instance.dense_distances();
  return matrix == matrix.transpose();
}

// ---- 2-opt -----------------------------------------------------------------------------------

std::optional<Delta> TwoOpt::evaluate(const Plan& plan, const Move& move) const {
  const int r = move.route_a;
  const int i = move.index_a;
  const int j = move.index_b;
  if (r < 0 || r >= plan.num_routes() || i < 0 || j <= i || j >= plan.route_size(r)) return std::nullopt;
  const NodeIndex p = plan.node_before(r, i);
  const NodeIndex q = plan.node_after(r, j);
  const NodeIndex a = plan.route(r)[static_cast<std::size_t>(i)];
  const NodeIndex b = plan.route(r)[static_cast<std::size_t>(j)];
  Distance change = plan.d(p, b) + plan.d(a, q) - plan.d(p, a) - plan.d(b, q);
  if (!symmetric_) change += reversal_change(plan, r, i, j);
  if (change > 0.0 && !plan.fits(plan.length(r) + change)) return std::nullopt;
  return Delta{0, change};
}

void TwoOpt::apply(Plan& plan, const Move& move) const {
  plan.reverse(move.route_a, move.index_a, move.index_b);
}

bool TwoOpt::improve(Plan& plan) const {
  bool changed = false;
  for (int r = 0; r < plan.num_routes(); ++r) changed |= improve_route(plan, r);
  return changed;
}

bool TwoOpt::improve_route(Plan& plan, int r) const {
  bool changed = false;
  {
    bool again = true;
    while (again) {
      again = false;
      const int size = plan.route_size(r);
      for (int i = 0; i + 1 < size; ++i) {
        if (out_of_time()) return changed;
        for (int j = i + 1; j < size; ++j) {
          const Move move{r, i, r, j};
          const auto delta = evaluate(plan, move);
          if (delta && improves(*delta)) {
            apply(plan, move);
            changed = again = true;
          }
        }
      }
    }
  }
  return changed;
}

// ---- Or-opt ----------------------------------------------------------------------------------

std::optional<Delta> OrOpt::evaluate(const Plan& plan, const Move& move) const {
  const int r = move.route_a;
  const int i = move.index_a;
  const int length = move.length;
  const int gap = move.index_b;
  if (r < 0 || r >= plan.num_routes()) return std::nullopt;
  const int size = plan.route_size(r);
  if (length < 1 || i < 0 || i + length > size || gap < 0 || gap > size) return std::nullopt;
  if (gap >= i && gap <= i + length) return std::nullopt;  // inside the segment or where it is
  const int last = i + length - 1;
  const NodeIndex p = plan.node_before(r, i);
  const NodeIndex q = plan.node_after(r, last);
  NodeIndex first_node = plan.route(r)[static_cast<std::size_t>(i)];
  NodeIndex last_node = plan.route(r)[static_cast<std::size_t>(last)];
  Distance change = 0.0;
  if (move.reversed) {
    std::swap(first_node, last_node);
    if (!symmetric_) change += reversal_change(plan, r, i, last);
  }
  const NodeIndex a = plan.node_before(r, gap);
  const NodeIndex b = plan.node_at_or_end(r, gap);
  change += plan.d(p, q) - plan.d(p, plan.route(r)[static_cast<std::size_t>(i)]) -
            plan.d(plan.route(r)[static_cast<std::size_t>(last)], q) + plan.d(a, first_node) +
            plan.d(last_node, b) - plan.d(a, b);
  if (change > 0.0 && !plan.fits(plan.length(r) + change)) return std::nullopt;
  return Delta{0, change};
}

void OrOpt::apply(Plan& plan, const Move& move) const {
  const auto& targets = plan.route(move.route_a);
  const auto begin = targets.begin() + move.index_a;
  std::vector<NodeIndex> segment(begin, begin + move.length);
  if (move.reversed) std::reverse(segment.begin(), segment.end());
  std::vector<NodeIndex> rest(targets.begin(), begin);
  rest.insert(rest.end(), begin + move.length, targets.end());
  const int at = move.index_b < move.index_a ? move.index_b : move.index_b - move.length;
  rest.insert(rest.begin() + at, segment.begin(), segment.end());
  plan.assign(move.route_a, std::move(rest));
}

bool OrOpt::improve(Plan& plan) const {
  bool changed = false;
  for (int r = 0; r < plan.num_routes(); ++r) changed |= improve_route(plan, r);
  return changed;
}

bool OrOpt::improve_route(Plan& plan, int r) const {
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
            if (screen >= -kDistanceTieTolerance && symmetric_) continue;
            Move move{r, i, r, gap};
            move.length = length;
            move.reversed = reversed != 0;
            const auto delta = evaluate(plan, move);
            if (delta && improves(*delta)) {
              apply(plan, move);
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

// ---- Relocate --------------------------------------------------------------------------------

std::optional<Delta> Relocate::evaluate(const Plan& plan, const Move& move) const {
  const int ra = move.route_a;
  const int rb = move.route_b;
  if (ra < 0 || rb < 0 || ra >= plan.num_routes() || rb >= plan.num_routes() || ra == rb) return std::nullopt;
  if (move.index_a < 0 || move.index_a >= plan.route_size(ra)) return std::nullopt;
  if (move.index_b < 0 || move.index_b > plan.route_size(rb)) return std::nullopt;
  const NodeIndex u = plan.route(ra)[static_cast<std::size_t>(move.index_a)];
  const Distance added = plan.insertion_cost(rb, move.index_b, u);
  if (!plan.fits(plan.length(rb) + added)) return std::nullopt;
  // Taking a target out lengthens its route when the matrix breaks the triangle inequality.
  if (!plan.fits(plan.length(ra) - plan.removal_gain(ra, move.index_a))) return std::nullopt;
  return Delta{0, added - plan.removal_gain(ra, move.index_a)};
}

void Relocate::apply(Plan& plan, const Move& move) const {
  const NodeIndex u = plan.route(move.route_a)[static_cast<std::size_t>(move.index_a)];
  plan.erase(move.route_a, move.index_a);
  plan.insert(move.route_b, move.index_b, u);
}

bool Relocate::improve(Plan& plan) const {
  bool changed = false;
  bool again = true;
  while (again) {
    again = false;
    for (NodeIndex u : plan.reachable()) {
      if (out_of_time()) return changed;
      if (!plan.is_routed(u)) continue;
      const auto try_move = [&](int rb, int gap) {
        const Move move{plan.route_of(u), plan.position_of(u), rb, gap};
        const auto delta = evaluate(plan, move);
        if (delta && improves(*delta)) {
          apply(plan, move);
          return true;
        }
        return false;
      };
      bool moved = false;
      for (NodeIndex v : (*neighbours_)[static_cast<std::size_t>(u)]) {
        const int rb = plan.route_of(v);
        if (rb < 0 || rb == plan.route_of(u)) continue;
        if (try_move(rb, plan.position_of(v)) || try_move(rb, plan.position_of(v) + 1)) {
          moved = true;
          break;
        }
      }
      if (!moved) {
        for (int rb = 0; rb < plan.num_routes() && !moved; ++rb) {
          if (plan.route_size(rb) == 0 && rb != plan.route_of(u)) moved = try_move(rb, 0);
        }
      }
      if (moved) changed = again = true;
    }
  }
  return changed;
}

// ---- Exchange --------------------------------------------------------------------------------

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

bool Exchange::improve(Plan& plan) const {
  bool changed = false;
  bool again = true;
  while (again) {
    again = false;
    for (NodeIndex u : plan.reachable()) {
      if (out_of_time()) return changed;
      if (!plan.is_routed(u)) continue;
      for (NodeIndex w : (*neighbours_)[static_cast<std::size_t>(u)]) {
        // u goes next to its neighbour w: swap u with w's route neighbours.
        const int rb = plan.route_of(w);
        if (rb < 0 || rb == plan.route_of(u)) continue;
        bool moved = false;
        for (int offset : {-1, 1}) {
          const int index_b = plan.position_of(w) + offset;
          const Move move{plan.route_of(u), plan.position_of(u), rb, index_b};
          const auto delta = evaluate(plan, move);
          if (delta && improves(*delta)) {
            apply(plan, move);
            moved = true;
            break;
          }
        }
        if (moved) {
          changed = again = true;
          break;
        }
      }
    }
  }
  return changed;
}

// ---- 2-opt* ----------------------------------------------------------------------------------

std::optional<Delta> TwoOptStar::evaluate(const Plan& plan, const Move& move) const {
  const int ra = move.route_a;
  const int rb = move.route_b;
  if (ra < 0 || rb < 0 || ra >= plan.num_routes() || rb >= plan.num_routes() || ra == rb) return std::nullopt;
  const int ia = move.index_a;
  const int ib = move.index_b;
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
  std::vector<NodeIndex> new_a(a.begin(), a.begin() + move.index_a);
  new_a.insert(new_a.end(), b.begin() + move.index_b, b.end());
  std::vector<NodeIndex> new_b(b.begin(), b.begin() + move.index_b);
  new_b.insert(new_b.end(), a.begin() + move.index_a, a.end());
  plan.assign(move.route_a, std::move(new_a), move.route_b, std::move(new_b));
}

bool TwoOptStar::improve(Plan& plan) const {
  bool changed = false;
  bool again = true;
  while (again) {
    again = false;
    for (int ra = 0; ra < plan.num_routes(); ++ra) {
      for (int rb = ra + 1; rb < plan.num_routes(); ++rb) {
        if (out_of_time()) return changed;
        if (improve_pair(plan, ra, rb)) changed = again = true;
      }
    }
  }
  return changed;
}

bool TwoOptStar::improve_pair(Plan& plan, int ra, int rb) const {
  bool changed = false;
  for (int ia = 0; ia <= plan.route_size(ra); ++ia) {
    if (out_of_time()) return changed;
    for (int ib = 0; ib <= plan.route_size(rb); ++ib) {
      const Move move{ra, ia, rb, ib};
      const auto delta = evaluate(plan, move);
      if (delta && improves(*delta)) {
        apply(plan, move);
        changed = true;
      }
    }
  }
  return changed;
}

// ---- Insert ----------------------------------------------------------------------------------

std::optional<Delta> Insert::evaluate(const Plan& plan, const Move& move) const {
  const int r = move.route_a;
  const NodeIndex u = move.node;
  if (r < 0 || r >= plan.num_routes() || move.index_a < 0 || move.index_a > plan.route_size(r))
    return std::nullopt;
  if (!plan.instance().is_target(u) || plan.is_routed(u)) return std::nullopt;
  const Distance added = plan.insertion_cost(r, move.index_a, u);
  if (!plan.fits(plan.length(r) + added)) return std::nullopt;
  return Delta{plan.instance().score(u), added};
}

void Insert::apply(Plan& plan, const Move& move) const { plan.insert(move.route_a, move.index_a, move.node); }

bool Insert::improve(Plan& plan) const {
  const int routes = plan.num_routes();
  const Instance& instance = plan.instance();
  // Per unrouted target and route: its cheapest gap and cost (recomputed only for the route that
  // changed after each insertion).
  struct Option {
    Distance cost = std::numeric_limits<Distance>::infinity();
    int gap = -1;
  };
  std::vector<Option> options(flat_size(instance.num_nodes(), routes));
  const auto option = [&](NodeIndex u, int r) -> Option& {
    return options[flat_index(u, r, routes)];
  };
  const auto refresh = [&](NodeIndex u, int r) {
    Option best;
    if (instance.score(u) > 0) {
      for (int gap = 0; gap <= plan.route_size(r); ++gap) {
        const Distance cost = plan.insertion_cost(r, gap, u);
        if (cost < best.cost) best = {cost, gap};
      }
      if (!plan.fits(plan.length(r) + best.cost)) best = Option{};
    }
    option(u, r) = best;
  };
  for (NodeIndex u : plan.unrouted()) {
    for (int r = 0; r < routes; ++r) refresh(u, r);
  }
  bool changed = false;
  while (true) {
    if (out_of_time()) return changed;
    NodeIndex best_node = -1;
    int best_route = -1;
    double best_priority = -1.0;
    for (NodeIndex u : plan.unrouted()) {
      for (int r = 0; r < routes; ++r) {
        const Option& o = option(u, r);
        if (o.gap < 0) continue;
        const double priority = insertion_priority(instance.score(u), o.cost);
        if (priority > best_priority || (priority == best_priority && u < best_node)) {
          best_priority = priority;
          best_node = u;
          best_route = r;
        }
      }
    }
    if (best_node < 0) break;
    plan.insert(best_route, option(best_node, best_route).gap, best_node);
    changed = true;
    for (NodeIndex u : plan.unrouted()) refresh(u, best_route);
  }
  return changed;
}

// ---- Replace ---------------------------------------------------------------------------------

std::pair<int, Distance> Replace::best_gap_without(const Plan& plan, int route, int index, NodeIndex node) {
  const auto& targets = plan.route(route);
  const int size = plan.route_size(route);
  if (size == 1) {
    return {0, plan.d(Instance::start_depot(), node) + plan.d(node, plan.instance().end_depot())};
  }
  const auto reduced_at = [&](int k) -> NodeIndex {
    if (k < 0) return Instance::start_depot();
    if (k >= size - 1) return plan.instance().end_depot();
    return targets[static_cast<std::size_t>(k < index ? k : k + 1)];
  };
  int best_gap = 0;
  Distance best_cost = std::numeric_limits<Distance>::infinity();
  for (int gap = 0; gap < size; ++gap) {
    const NodeIndex a = reduced_at(gap - 1);
    const NodeIndex b = reduced_at(gap);
    const Distance cost = plan.d(a, node) + plan.d(node, b) - plan.d(a, b);
    if (cost < best_cost) {
      best_cost = cost;
      best_gap = gap;
    }
  }
  return {best_gap, best_cost};
}

std::optional<Delta> Replace::evaluate(const Plan& plan, const Move& move) const {
  const int r = move.route_a;
  const NodeIndex u = move.node;
  if (r < 0 || r >= plan.num_routes() || move.index_a < 0 || move.index_a >= plan.route_size(r))
    return std::nullopt;
  if (!plan.instance().is_target(u) || plan.is_routed(u)) return std::nullopt;
  const int size = plan.route_size(r);
  if (move.index_b < 0 || move.index_b > size - 1) return std::nullopt;
  const NodeIndex v = plan.route(r)[static_cast<std::size_t>(move.index_a)];
  Distance new_length = 0.0;
  if (size == 1) {
    new_length = plan.d(Instance::start_depot(), u) + plan.d(u, plan.instance().end_depot());
  } else {
    const auto& targets = plan.route(r);
    const auto reduced_at = [&](int k) -> NodeIndex {
      if (k < 0) return Instance::start_depot();
      if (k >= size - 1) return plan.instance().end_depot();
      return targets[static_cast<std::size_t>(k < move.index_a ? k : k + 1)];
    };
    const NodeIndex a = reduced_at(move.index_b - 1);
    const NodeIndex b = reduced_at(move.index_b);
    new_length =
        plan.length(r) - plan.removal_gain(r, move.index_a) + plan.d(a, u) + plan.d(u, b) - plan.d(a, b);
  }
  if (!plan.fits(new_length)) return std::nullopt;
  return Delta{plan.instance().score(u) - plan.instance().score(v), new_length - plan.length(r)};
}

void Replace::apply(Plan& plan, const Move& move) const {
  plan.erase(move.route_a, move.index_a);
  plan.insert(move.route_a, move.index_b, move.node);
}

bool Replace::improve(Plan& plan) const {
  const Instance& instance = plan.instance();
  CheapestInsertions cheapest(plan);
  bool changed = false;
  while (true) {
    std::optional<Move> best_move;
    Delta best_delta;
    for (int r = 0; r < plan.num_routes(); ++r) {
      for (int i = 0; i < plan.route_size(r); ++i) {
        if (out_of_time()) return changed;
        const NodeIndex v = plan.route(r)[static_cast<std::size_t>(i)];
        const Distance freed = plan.length(r) - plan.removal_gain(r, i);
        for (NodeIndex u : plan.unrouted()) {
          const Score gain = instance.score(u) - instance.score(v);
          if (gain < 0 || (best_move && gain < best_delta.score)) continue;
          const Distance bound = insertion_bound_without(plan, r, i, u, cheapest.get(plan, r, u));
          if (!plan.fits(freed + bound)) continue;
          if (gain == 0 && bound >= plan.removal_gain(r, i)) continue;  // cannot shorten either
          const auto [gap, cost] = best_gap_without(plan, r, i, u);
          if (!plan.fits(plan.length(r) - plan.removal_gain(r, i) + cost)) continue;
          const Delta delta{gain, cost - plan.removal_gain(r, i)};
          if (!improves(delta)) continue;
          if (!best_move || preferred(delta, best_delta)) {
            Move move{r, i, r, gap};
            move.node = u;
            best_move = move;
            best_delta = delta;
          }
        }
      }
    }
    if (!best_move) break;
    apply(plan, *best_move);
    cheapest.invalidate_all();  // the unrouted set changed
    changed = true;
  }
  return changed;
}

// ---- Ejection insert ------------------------------------------------------------------------

std::optional<Delta> EjectionInsert::evaluate(const Plan& plan, const Move& move) const {
  const int ra = move.route_a;
  const int rb = move.route_b;
  const NodeIndex u = move.node;
  if (ra < 0 || rb < 0 || ra >= plan.num_routes() || rb >= plan.num_routes() || ra == rb) return std::nullopt;
  if (!plan.instance().is_target(u) || plan.is_routed(u)) return std::nullopt;
  if (move.index_a < 0 || move.index_a >= plan.route_size(ra)) return std::nullopt;
  if (move.index_c < 0 || move.index_c > plan.route_size(rb)) return std::nullopt;
  Move replace = move;
  replace.route_b = ra;
  const auto replaced = Replace{}.evaluate(plan, replace);
  if (!replaced) return std::nullopt;
  const NodeIndex v = plan.route(ra)[static_cast<std::size_t>(move.index_a)];
  const Distance added = plan.insertion_cost(rb, move.index_c, v);
  if (!plan.fits(plan.length(rb) + added)) return std::nullopt;
  return Delta{plan.instance().score(u), replaced->distance + added};
}

void EjectionInsert::apply(Plan& plan, const Move& move) const {
  const NodeIndex v = plan.route(move.route_a)[static_cast<std::size_t>(move.index_a)];
  plan.erase(move.route_a, move.index_a);
  plan.insert(move.route_a, move.index_b, move.node);
  plan.insert(move.route_b, move.index_c, v);
}

bool EjectionInsert::improve(Plan& plan) const {
  const Instance& instance = plan.instance();
  const int routes = plan.num_routes();
  if (routes < 2) return false;
  bool changed = false;
  while (true) {
    CheapestInsertions cheapest(plan);
    // Per routed target and route: its cheapest gap there (only used for other routes).
    std::vector<std::pair<int, Distance>> into(flat_size(instance.num_nodes(), routes));
    std::vector<char> into_fresh(static_cast<std::size_t>(routes), 0);
    const auto into_route = [&](NodeIndex v, int r) -> std::pair<int, Distance> {
      if (!into_fresh[static_cast<std::size_t>(r)]) {
        for (NodeIndex w : plan.reachable()) {
          if (!plan.is_routed(w) || plan.route_of(w) == r) continue;
          int best_gap = 0;
          Distance best_cost = std::numeric_limits<Distance>::infinity();
          for (int gap = 0; gap <= plan.route_size(r); ++gap) {
            const Distance cost = plan.insertion_cost(r, gap, w);
            if (cost < best_cost) {
              best_cost = cost;
              best_gap = gap;
            }
          }
          into[flat_index(w, r, routes)] = {best_gap, best_cost};
        }
        into_fresh[static_cast<std::size_t>(r)] = 1;
      }
      return into[flat_index(v, r, routes)];
    };
    std::vector<NodeIndex> order = plan.unrouted();
    std::sort(order.begin(), order.end(), [&](NodeIndex a, NodeIndex b) {
      return instance.score(a) != instance.score(b) ? instance.score(a) > instance.score(b) : a < b;
    });
    std::optional<Move> best_move;
    Delta best_delta;
    for (NodeIndex u : order) {
      if (out_of_time()) return changed;
      if (instance.score(u) <= 0) continue;
      if (best_move && instance.score(u) < best_delta.score) break;
      for (int ra = 0; ra < routes; ++ra) {
        for (int i = 0; i < plan.route_size(ra); ++i) {
          const Distance reduced = plan.length(ra) - plan.removal_gain(ra, i);
          if (!plan.fits(reduced + insertion_bound_without(plan, ra, i, u, cheapest.get(plan, ra, u))))
            continue;
          const auto [gap, cost] = Replace::best_gap_without(plan, ra, i, u);
          if (!plan.fits(reduced + cost)) continue;
          const NodeIndex v = plan.route(ra)[static_cast<std::size_t>(i)];
          for (int rb = 0; rb < routes; ++rb) {
            if (rb == ra) continue;
            const auto [gap_b, cost_b] = into_route(v, rb);
            if (!plan.fits(plan.length(rb) + cost_b)) continue;
            const Delta delta{instance.score(u), reduced + cost - plan.length(ra) + cost_b};
            if (!best_move || preferred(delta, best_delta)) {
              Move move{ra, i, rb, gap};
              move.node = u;
              move.index_c = gap_b;
              best_move = move;
              best_delta = delta;
            }
          }
        }
      }
    }
    if (!best_move) break;
    apply(plan, *best_move);
    changed = true;
  }
  return changed;
}

// ---- Insert and shorten ---------------------------------------------------------------------

std::vector<NodeIndex> InsertAndShorten::shortened(const Plan& plan, const Move& move) const {
  Plan scratch = plan;
  scratch.insert(move.route_a, move.index_a, move.node);  // may overflow: shortening follows
  while (two_opt_.improve_route(scratch, move.route_a) | or_opt_.improve_route(scratch, move.route_a)) {
  }
  return scratch.route(move.route_a);
}

std::optional<Delta> InsertAndShorten::evaluate(const Plan& plan, const Move& move) const {
  const int r = move.route_a;
  const NodeIndex u = move.node;
  if (r < 0 || r >= plan.num_routes() || move.index_a < 0 || move.index_a > plan.route_size(r))
    return std::nullopt;
  if (!plan.instance().is_target(u) || plan.is_routed(u)) return std::nullopt;
  const Distance length = path_length(plan.instance(), shortened(plan, move));
  if (!plan.fits(length)) return std::nullopt;
  return Delta{plan.instance().score(u), length - plan.length(r)};
}

void InsertAndShorten::apply(Plan& plan, const Move& move) const {
  std::vector<NodeIndex> targets = shortened(plan, move);
  plan.insert(move.route_a, move.index_a, move.node);
  plan.assign(move.route_a, std::move(targets));
}

bool InsertAndShorten::improve(Plan& plan) const {
  const Instance& instance = plan.instance();
  bool changed = false;
  bool again = true;
  while (again) {
    again = false;
    std::vector<NodeIndex> order = plan.unrouted();
    std::sort(order.begin(), order.end(), [&](NodeIndex a, NodeIndex b) {
      return instance.score(a) != instance.score(b) ? instance.score(a) > instance.score(b) : a < b;
    });
    for (NodeIndex u : order) {
      if (out_of_time()) return changed;
      if (instance.score(u) <= 0 || plan.is_routed(u)) continue;
      for (int r = 0; r < plan.num_routes(); ++r) {
        int best_gap = 0;
        Distance best_cost = std::numeric_limits<Distance>::infinity();
        for (int gap = 0; gap <= plan.route_size(r); ++gap) {
          const Distance cost = plan.insertion_cost(r, gap, u);
          if (cost < best_cost) {
            best_cost = cost;
            best_gap = gap;
          }
        }
        const Distance overflow = plan.length(r) + best_cost - instance.flight_range();
        if (overflow > max_overflow_ * plan.length(r)) continue;
        Move move{r, best_gap};
        move.node = u;
        const auto delta = evaluate(plan, move);
        if (delta && improves(*delta)) {
          apply(plan, move);
          changed = again = true;
          break;
        }
      }
    }
  }
  return changed;
}

// ---- Drop and fill ---------------------------------------------------------------------------

std::vector<NodeIndex> DropAndFill::refill(const Plan& plan, int route, int index, Delta& delta,
                                           const std::vector<Distance>* cheapest) {
  const Instance& instance = plan.instance();
  std::vector<NodeIndex> targets = plan.route(route);
  const NodeIndex dropped = targets[static_cast<std::size_t>(index)];
  const Distance reduced_length = plan.length(route) - plan.removal_gain(route, index);
  // Only targets whose insertion bound fits into the freed range can come in.
  std::vector<NodeIndex> pool;
  for (NodeIndex u : plan.unrouted()) {
    if (instance.score(u) <= 0) continue;
    const Distance full =
        cheapest != nullptr ? (*cheapest)[static_cast<std::size_t>(u)] : cheapest_insertion(plan, route, u);
    if (plan.fits(reduced_length + insertion_bound_without(plan, route, index, u, full))) pool.push_back(u);
  }
  targets.erase(targets.begin() + index);
  pool.push_back(dropped);
  Distance length = path_length(instance, targets);
  Score score_change = -instance.score(dropped);
  while (true) {
    std::size_t best_slot = pool.size();
    int best_gap = -1;
    double best_priority = -1.0;
    const int size = static_cast<int>(targets.size());
    for (std::size_t k = 0; k < pool.size(); ++k) {
      const NodeIndex u = pool[k];
      Distance cost = std::numeric_limits<Distance>::infinity();
      int gap = -1;
      for (int g = 0; g <= size; ++g) {
        const NodeIndex a = g == 0 ? Instance::start_depot() : targets[static_cast<std::size_t>(g - 1)];
        const NodeIndex b = g == size ? instance.end_depot() : targets[static_cast<std::size_t>(g)];
        const Distance c = size == 0 ? instance.round_trip(u) : plan.d(a, u) + plan.d(u, b) - plan.d(a, b);
        if (c < cost) {
          cost = c;
          gap = g;
        }
      }
      if (!plan.fits(length + cost)) continue;
      const double priority = insertion_priority(instance.score(u), cost);
      if (priority > best_priority) {
        best_priority = priority;
        best_slot = k;
        best_gap = gap;
      }
    }
    if (best_slot == pool.size()) break;
    const NodeIndex chosen = pool[best_slot];
    targets.insert(targets.begin() + best_gap, chosen);
    length = path_length(instance, targets);
    score_change += instance.score(chosen);
    pool.erase(pool.begin() + static_cast<std::ptrdiff_t>(best_slot));
  }
  if (!plan.fits(length)) {
    // Only on a matrix that breaks the triangle inequality: the drop lengthened the route past the
    // range and nothing refilled it. No move.
    delta = Delta{};
    return plan.route(route);
  }
  delta = Delta{score_change, length - plan.length(route)};
  return targets;
}

std::optional<Delta> DropAndFill::evaluate(const Plan& plan, const Move& move) const {
  const int r = move.route_a;
  if (r < 0 || r >= plan.num_routes() || move.index_a < 0 || move.index_a >= plan.route_size(r))
    return std::nullopt;
  Delta delta;
  refill(plan, r, move.index_a, delta);
  return delta;
}

void DropAndFill::apply(Plan& plan, const Move& move) const {
  Delta delta;
  plan.assign(move.route_a, refill(plan, move.route_a, move.index_a, delta));
}

bool DropAndFill::improve(Plan& plan) const {
  bool changed = false;
  bool again = true;
  std::vector<Distance> cheapest(static_cast<std::size_t>(plan.instance().num_nodes()));
  while (again) {
    again = false;
    for (int r = 0; r < plan.num_routes(); ++r) {
      for (NodeIndex u : plan.unrouted())
        cheapest[static_cast<std::size_t>(u)] = cheapest_insertion(plan, r, u);
      for (int i = 0; i < plan.route_size(r); ++i) {
        if (out_of_time()) return changed;
        Delta delta;
        auto targets = refill(plan, r, i, delta, &cheapest);
        if (improves(delta)) {
          plan.assign(r, std::move(targets));
          for (NodeIndex u : plan.unrouted())
            cheapest[static_cast<std::size_t>(u)] = cheapest_insertion(plan, r, u);
          changed = again = true;
        }
      }
    }
  }
  return changed;
}

}  // namespace uavcover::mmas_ls
