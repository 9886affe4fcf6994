#include "solvers/mip/route_bound.h"

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <functional>
#include <iterator>
#include <limits>
#include <map>
#include <optional>
#include <queue>
#include <stdexcept>
#include <utility>

#include "solvers/flat_index.h"
#include "solvers/mip/completion_bound.h"
#include "solvers/routes/route_model.h"

namespace uavcover::mip {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
// A route joins the master only when its reduced profit beats this (LP noise is ~1e-9).
constexpr double kImprovingProfit = 1e-7;
// Reduced profits at most this are treated as zero when deciding which targets pricing visits.
constexpr double kZeroProfit = 1e-9;
// A master column used by the LP solution.
constexpr double kUsedColumn = 1e-6;
// Smoothing weights below this are rounding noise: the point is the master's duals.
constexpr double kNegligibleWeight = 1e-9;
// Labels between deadline checks.
constexpr long long kLabelsPerCheck = 4096;

using Memory = std::uint32_t;
// A subset-row cut counts as violated, and is added, only beyond this (noise and tail-off).
constexpr double kMinCutViolation = 0.02;

// The ng-neighbourhood N(v) of every target: v itself first, then near targets. A label at v
// remembers, as bits over N(v), which of those targets it visited since it last left them alone.
class Neighbourhoods {
 public:
  Neighbourhoods(const TopFormulation& f, int initial_size, int max_size)
      : nodes_(f.end_node() + 1),
        max_size_(std::clamp(max_size, 1, 32)),
        members_(static_cast<std::size_t>(nodes_)),
        position_(flat_size(nodes_, nodes_), -1) {
    // Nearness by the shorter arc either way; targets with no arc between them never neighbour.
    std::vector<double> gap(flat_size(nodes_, nodes_), kInfinity);
    for (const Arc& arc : f.arcs) {
      auto& forward = gap[flat_index(arc.tail, arc.head, nodes_)];
      auto& backward = gap[flat_index(arc.head, arc.tail, nodes_)];
      forward = std::min(forward, arc.length);
      backward = std::min(backward, arc.length);
    }
    const int size = std::clamp(initial_size, 1, max_size_);
    for (int v = 1; v <= f.num_targets(); ++v) {
      std::vector<int> others;
      for (int u = 1; u <= f.num_targets(); ++u) {
        if (u != v && std::isfinite(gap[flat_index(v, u, nodes_)])) others.push_back(u);
      }
      std::stable_sort(others.begin(), others.end(), [&](int a, int b) {
        return gap[flat_index(v, a, nodes_)] < gap[flat_index(v, b, nodes_)];
      });
      add(v, v);
      for (std::size_t k = 0; k < others.size() && static_cast<int>(members_[static_cast<std::size_t>(v)].size()) < size; ++k) {
        add(v, others[k]);
      }
    }
  }

  // Adds u to N(v); false when it is there already or N(v) is full.
  bool add(int v, int u) {
    auto& list = members_[static_cast<std::size_t>(v)];
    if (position(v, u) >= 0 || static_cast<int>(list.size()) >= max_size_) return false;
    position_[flat_index(v, u, nodes_)] = static_cast<std::int8_t>(list.size());
    list.push_back(u);
    return true;
  }

  // N(v) for every local node, in the order they joined (v first).
  const std::vector<std::vector<int>>& members() const { return members_; }

  // True when a label at `at` with `memory` may not go on to `target`.
  bool forbids(int at, Memory memory, int target) const {
    const int bit = position(at, target);
    return bit >= 0 && ((memory >> bit) & 1U) != 0;
  }

  // The memory on arriving at `to` from `from`: `to` itself, and what `from` remembered of N(to).
  Memory extend(int from, Memory memory, int to) const { return (Memory{1} << position(to, to)) | translate(from, memory, to); }

  // The targets of `memory` (bits over N(from)) that are in N(to), as bits over N(to).
  Memory translate(int from, Memory memory, int to) const {
    Memory kept = 0;
    const auto& list = members_[static_cast<std::size_t>(from)];
    while (memory != 0) {
      const int bit = std::countr_zero(memory);
      memory &= memory - 1;
      const int at = position(to, list[static_cast<std::size_t>(bit)]);
      if (at >= 0) kept |= Memory{1} << at;
    }
    return kept;
  }

 private:
  int position(int v, int u) const { return position_[flat_index(v, u, nodes_)]; }

  int nodes_;
  int max_size_;
  std::vector<std::vector<int>> members_;
  std::vector<std::int8_t> position_;
};

// Per subset-row cut, one bit: its triple was visited an odd number of times.
class CutMemory {
 public:
  bool odd(int cut) const { return ((words_[word(cut)] >> bit(cut)) & 1U) != 0; }
  void flip(int cut) { words_[word(cut)] ^= std::uint64_t{1} << bit(cut); }
  void set(int cut) { words_[word(cut)] |= std::uint64_t{1} << bit(cut); }
  // The cuts odd in both.
  CutMemory both(const CutMemory& other) const {
    CutMemory result;
    for (std::size_t w = 0; w < kWords; ++w) result.words_[w] = words_[w] & other.words_[w];
    return result;
  }
  // The cuts odd here and even in `other`.
  CutMemory only_here(const CutMemory& other) const {
    CutMemory result;
    for (std::size_t w = 0; w < kWords; ++w) result.words_[w] = words_[w] & ~other.words_[w];
    return result;
  }
  template <class Visit>
  void for_each_odd(Visit visit) const {
    for (std::size_t w = 0; w < kWords; ++w) {
      for (std::uint64_t bits = words_[w]; bits != 0; bits &= bits - 1) {
        visit(static_cast<int>(64 * w) + std::countr_zero(bits));
      }
    }
  }

 private:
  static constexpr std::size_t kWords = (RouteBoundOptions::kMaxSubsetRowCuts + 63) / 64;
  static std::size_t word(int cut) { return static_cast<std::size_t>(cut) / 64; }
  static int bit(int cut) { return cut % 64; }
  std::array<std::uint64_t, kWords> words_{};
};

struct Label {
  int node = 0;
  int parent = -1;
  Distance length = 0.0;
  double profit = 0.0;  // reduced profit collected so far, net of the cut duals charged
  Memory memory = 0;
  CutMemory cuts;
};

// The subset-row cuts pricing charges (those with a positive dual): per local node the cuts whose
// triple holds it and those whose memory does, and each cut's dual σ. Every second visit to a cut's
// triple within its memory pays its σ.
struct CutPrices {
  std::vector<std::vector<int>> of_node;  // empty: no cut is charged
  std::vector<CutMemory> kept_at;
  std::vector<double> sigma;

  // Visiting `node`: forgets the parities of the cuts whose memory misses it, flips those of its
  // triples and returns the duals charged.
  double visit(int node, CutMemory& memory) const {
    if (of_node.empty()) return 0.0;
    memory = memory.both(kept_at[static_cast<std::size_t>(node)]);
    double charge = 0.0;
    for (const int k : of_node[static_cast<std::size_t>(node)]) {
      if (memory.odd(k)) charge += sigma[static_cast<std::size_t>(k)];
      memory.flip(k);
    }
    return charge;
  }
  // The duals of the cuts in `odd`: what completing those parities may cost at most once each.
  double charge(const CutMemory& odd) const {
    if (of_node.empty()) return 0.0;
    double total = 0.0;
    odd.for_each_odd([&](int k) { total += sigma[static_cast<std::size_t>(k)]; });
    return total;
  }
};

struct Pricing {
  bool complete = false;         // every ng-route was considered
  double best = -kInfinity;      // largest reduced profit of a route (valid when complete)
  std::vector<std::vector<int>> routes;  // improving routes, best first
  long long labels = 0;
};

// True when dropping a target from a route never makes it longer and never needs a missing arc:
// then targets of zero or negative reduced profit can be left out of pricing.
bool shortcuts_hold(const TopFormulation& f) {
  const int nodes = f.end_node() + 1;
  std::vector<double> length(flat_size(nodes, nodes), kInfinity);
  for (const Arc& arc : f.arcs) length[flat_index(arc.tail, arc.head, nodes)] = arc.length;
  for (int j = 1; j <= f.num_targets(); ++j) {
    for (int in : f.arcs_in[static_cast<std::size_t>(j)]) {
      const Arc& first = f.arcs[static_cast<std::size_t>(in)];
      for (int out : f.arcs_out[static_cast<std::size_t>(j)]) {
        const Arc& second = f.arcs[static_cast<std::size_t>(out)];
        if (first.tail == second.head || (first.tail == 0 && second.head == f.end_node())) continue;
        const double direct = length[flat_index(first.tail, second.head, nodes)];
        if (!(direct <= first.length + second.length + 1e-9)) return false;
      }
    }
  }
  return true;
}

// The best routes found so far: their reduced profits and how to rebuild them (a label grown
// from the start, and unless -1 one grown back from the end that it joins). Up to `capacity` of
// them are kept; the best one's value is exact when the labelling completes.
class ImprovingRoutes {
 public:
  explicit ImprovingRoutes(int capacity) : capacity_(static_cast<std::size_t>(std::max(1, capacity))) {}
  void offer(double value, int from_start, int to_end) {
    best_ = std::max(best_, value);
    if (value <= kImprovingProfit) return;
    if (kept_.size() == capacity_) {
      if (value <= kept_.front().value) return;
      std::pop_heap(kept_.begin(), kept_.end(), Worse{});
      kept_.pop_back();
    }
    kept_.push_back(Found{value, from_start, to_end});
    std::push_heap(kept_.begin(), kept_.end(), Worse{});
  }
  double best() const { return best_; }
  // Below this a route neither improves nor enters the kept ones.
  double cutoff() const { return kept_.size() == capacity_ ? kept_.front().value : kImprovingProfit; }
  struct Found {
    double value;
    int from_start;
    int to_end;
  };
  std::vector<Found> best_first() const {
    std::vector<Found> sorted = kept_;
    std::sort(sorted.begin(), sorted.end(), [](const Found& x, const Found& y) { return x.value > y.value; });
    return sorted;
  }

 private:
  struct Worse {
    bool operator()(const Found& x, const Found& y) const { return x.value > y.value; }
  };
  std::size_t capacity_;
  std::vector<Found> kept_;  // a min-heap on value
  double best_ = -kInfinity;
};

// The undominated labels at one node, field by field and by decreasing profit. The dominance
// scans over them are the hot loop of the whole bound. A label that may dominate a new one
// collected no less, one the new label may dominate no more: kept in profit order, each scan reads
// only its side of the new label's profit. The scans read every length and profit, and the
// memories only of the few that pass, so those two are packed apart (16 bytes per label, not 48).
struct LiveLabels {
  struct Key {
    Distance length;
    double profit;
  };
  std::vector<Key> keys;
  std::vector<Memory> memory;
  std::vector<CutMemory> cuts;
  std::vector<int> index;  // into the labelling's labels

  std::size_t size() const { return keys.size(); }
  // The labels [0, k) collected at least `profit`, the rest less.
  std::size_t first_below(double profit) const {
    return static_cast<std::size_t>(
        std::partition_point(keys.begin(), keys.end(), [&](const Key& key) { return key.profit >= profit; }) -
        keys.begin());
  }
  // The labels [k, size) collected at most `profit`.
  std::size_t first_at_most(double profit) const {
    return static_cast<std::size_t>(
        std::partition_point(keys.begin(), keys.end(), [&](const Key& key) { return key.profit > profit; }) -
        keys.begin());
  }
  void insert(Key key, Memory ng_memory, const CutMemory& cut_memory, int label) {
    const auto at = static_cast<std::ptrdiff_t>(first_below(key.profit));
    keys.insert(keys.begin() + at, key);
    memory.insert(memory.begin() + at, ng_memory);
    cuts.insert(cuts.begin() + at, cut_memory);
    index.insert(index.begin() + at, label);
  }
  // Keeps, from position `from` on, the labels `drop(k)` is false for, in their order.
  template <class Drop>
  void remove_if_from(std::size_t from, Drop drop) {
    std::size_t kept = from;
    for (std::size_t k = from; k < keys.size(); ++k) {
      if (drop(k)) continue;
      if (kept != k) {
        keys[kept] = keys[k];
        memory[kept] = memory[k];
        cuts[kept] = cuts[k];
        index[kept] = index[k];
      }
      ++kept;
    }
    keys.resize(kept);
    memory.resize(kept);
    cuts.resize(kept);
    index.resize(kept);
  }
};

// The labels of a labelling over ng-paths from one depot: forward from the start (a label's node
// is its last target) or backward from the end (its first target; `memory` then remembers the
// targets visited after it).
struct Labelling {
  std::vector<Label> labels;
  std::vector<char> dead;  // dominated after it was created
  bool stopped = false;    // label limit or deadline
  bool truncated = false;  // a heuristic labelling dropped undominated labels
};

// Labels grown shortest first, none longer than `max_length`; a label is dropped when another at
// its node is no longer, collects no less and remembers a subset of what it remembers, and when
// even its prospect cannot beat what `found` already holds. Forward labels closed into routes are
// offered to `found`.
// With `labels_per_node` > 0 it is a heuristic: a node keeps at most that many labels (those that
// collected most), which finds improving routes fast while the duals are still far off.
Labelling grow_labels(const TopFormulation& f, const Neighbourhoods& ng, const std::vector<double>& profit,
                      const CutPrices& cuts, double mu, double length_weight, const std::vector<char>& candidate,
                      const std::vector<char>& arc_allowed,
                      PathSide side, Distance max_length, int labels_per_node, long long label_limit,
                      const Deadline& deadline, ImprovingRoutes& found) {
  const PathDirection direction(f, side);
  const auto& to_other_depot = direction.to_other_depot;
  const int end = f.end_node();
  const ProspectBound prospect(f, profit, candidate, side, &deadline);
  // Only start labels close into routes (over their arc into the end depot).
  std::vector<Distance> closing = direction.forward ? closing_lengths(f) : std::vector<Distance>{};
  if (direction.forward && !arc_allowed.empty()) {
    for (const int arc : f.arcs_in[static_cast<std::size_t>(end)]) {
      const auto tail = static_cast<std::size_t>(f.arcs[static_cast<std::size_t>(arc)].tail);
      if (!arc_allowed[static_cast<std::size_t>(arc)]) closing[tail] = kInfinity;
    }
  }

  Labelling result;
  std::vector<Label>& labels = result.labels;
  std::vector<LiveLabels> live(static_cast<std::size_t>(end + 1));
  using Entry = std::pair<Distance, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
  labels.push_back(Label{direction.depot, -1, 0.0, 0.0, 0, CutMemory{}});
  result.dead.push_back(0);
  queue.emplace(0.0, 0);

  while (!queue.empty()) {
    if (static_cast<long long>(labels.size()) > label_limit) {
      result.stopped = true;
      return result;
    }
    const int index = queue.top().second;
    queue.pop();
    if (result.dead[static_cast<std::size_t>(index)]) continue;
    const Label label = labels[static_cast<std::size_t>(index)];
    if (direction.forward && label.node != direction.depot) {
      const Distance closed = label.length + closing[static_cast<std::size_t>(label.node)];
      if (closed <= f.range_limit) found.offer(label.profit - length_weight * closed - mu, index, -1);
    }
    // Nothing beyond this label can beat the best route so far (nor be improving): it is not
    // extended, and not joined either (it stays in `live`, where it still dominates).
    const double prospect_here = label.profit + prospect(label.node, label.length) -
                                 length_weight * (label.length + to_other_depot[static_cast<std::size_t>(label.node)]) - mu;
    if (prospect_here <= std::max(found.best(), kImprovingProfit)) {
      result.dead[static_cast<std::size_t>(index)] = 1;
      continue;
    }
    for (int arc_index : direction.arcs_on[static_cast<std::size_t>(label.node)]) {
      if (!arc_allowed.empty() && !arc_allowed[static_cast<std::size_t>(arc_index)]) continue;
      const Arc& arc = f.arcs[static_cast<std::size_t>(arc_index)];
      const int next = direction.next(arc);
      if (next == direction.other_depot || !candidate[static_cast<std::size_t>(next)]) continue;
      if (ng.forbids(label.node, label.memory, next)) continue;
      const Distance length = label.length + arc.length;
      if (length > max_length || length + to_other_depot[static_cast<std::size_t>(next)] > f.range_limit) continue;
      CutMemory cut_memory = label.cuts;
      const double collected = label.profit + profit[static_cast<std::size_t>(next)] - cuts.visit(next, cut_memory);
      if (collected + prospect(next, length) - length_weight * (length + to_other_depot[static_cast<std::size_t>(next)]) - mu <=
          std::max(found.best(), kImprovingProfit)) {
        continue;
      }
      const Memory memory = ng.extend(label.node, label.memory, next);
      auto& here = live[static_cast<std::size_t>(next)];
      // A cut parity one label has odd and the other even may cost the first its σ once more.
      bool dominated = false;
      for (std::size_t k = 0, richer = here.first_below(collected); k < richer; ++k) {
        const LiveLabels::Key& o = here.keys[k];
        if (o.length <= length && (here.memory[k] & ~memory) == 0 &&
            o.profit - cuts.charge(here.cuts[k].only_here(cut_memory)) >= collected) {
          dominated = true;
          break;
        }
      }
      if (dominated) continue;
      here.remove_if_from(here.first_at_most(collected), [&](std::size_t k) {
        const LiveLabels::Key& o = here.keys[k];
        if (length <= o.length && (memory & ~here.memory[k]) == 0 &&
            collected - cuts.charge(cut_memory.only_here(here.cuts[k])) >= o.profit) {
          result.dead[static_cast<std::size_t>(here.index[k])] = 1;
          return true;
        }
        return false;
      });
      if (labels_per_node > 0 && static_cast<int>(here.size()) >= labels_per_node) {
        result.truncated = true;
        // The poorest by what it collected net of its length (the length weighs in phase 2), the
        // newest of equals: the choice must not hang on the order the labels are stored in.
        const auto net = [&](std::size_t k) { return here.keys[k].profit - length_weight * here.keys[k].length; };
        std::size_t poorest = 0;
        for (std::size_t k = 1; k < here.size(); ++k) {
          if (net(k) < net(poorest) || (net(k) == net(poorest) && here.index[k] > here.index[poorest])) poorest = k;
        }
        if (net(poorest) >= collected - length_weight * length) continue;
        result.dead[static_cast<std::size_t>(here.index[poorest])] = 1;
        here.remove_if_from(poorest, [&](std::size_t k) { return k == poorest; });
      }
      const int added = static_cast<int>(labels.size());
      labels.push_back(Label{next, index, length, collected, memory, cut_memory});
      result.dead.push_back(0);
      here.insert({length, collected}, memory, cut_memory, added);
      queue.emplace(length, added);
      if (added % kLabelsPerCheck == 0 && deadline.expired()) {
        result.stopped = true;
        return result;
      }
    }
  }
  return result;
}

// Joins every forward label to the backward labels across the middle of the range: a route
// splits uniquely into its longest start path within half the range, the arc leaving it and the
// rest (at most half the range long). The join is an ng-route when no target is remembered by
// both halves (Baldacci, Mingozzi, Roberti 2011). A cut both halves visit an odd number of times is
// charged once more.
void join_halves(const TopFormulation& f, const Neighbourhoods& ng, const CutPrices& cuts, double mu,
                 double length_weight, Distance half,
                 const std::vector<char>& arc_allowed, const Labelling& starts, const Labelling& ends,
                 const Deadline& deadline, ImprovingRoutes& found, bool& stopped) {
  const int end = f.end_node();
  // Per first target, the undominated backward labels by increasing length, each with the largest
  // net profit (profit less the weighted length) up to it. A start path leaves room for a prefix
  // of them; its scan runs back from the longest that fits and stops once no shorter one can
  // improve. (Most tails do not fit: scanning them by profit instead read a thousand too long per
  // join on p4.4.m.) The scan reads what it tests from one packed array, not from the labels.
  struct EndKey {
    double profit;
    Distance length;
    double best_net_up_to_here;
    Memory memory;
    int label;
  };
  std::vector<std::vector<EndKey>> ends_at(static_cast<std::size_t>(end + 1));
  for (std::size_t k = 1; k < ends.labels.size(); ++k) {
    if (ends.dead[k]) continue;
    const Label& label = ends.labels[k];
    ends_at[static_cast<std::size_t>(label.node)].push_back(
        EndKey{label.profit, label.length, 0.0, label.memory, static_cast<int>(k)});
  }
  for (auto& list : ends_at) {
    std::stable_sort(list.begin(), list.end(), [](const EndKey& x, const EndKey& y) { return x.length < y.length; });
    double best_net = -kInfinity;
    for (EndKey& key : list) {
      best_net = std::max(best_net, key.profit - length_weight * key.length);
      key.best_net_up_to_here = best_net;
    }
  }
  long long joins = 0;
  for (std::size_t s_index = 0; s_index < starts.labels.size(); ++s_index) {
    if (starts.dead[s_index]) continue;
    const Label& head = starts.labels[s_index];
    for (const int arc_index : f.arcs_out[static_cast<std::size_t>(head.node)]) {
      if (!arc_allowed.empty() && !arc_allowed[static_cast<std::size_t>(arc_index)]) continue;
      const Arc& arc = f.arcs[static_cast<std::size_t>(arc_index)];
      const Distance length = head.length + arc.length;
      // Within the first half the grown path is a start label of its own.
      if (arc.head == end || length <= half || ng.forbids(head.node, head.memory, arc.head)) continue;
      const auto& tails = ends_at[static_cast<std::size_t>(arc.head)];
      const double head_net = head.profit - length_weight * length - mu;
      if (tails.empty() || head_net + tails.back().best_net_up_to_here <= found.cutoff()) continue;
      const auto fitting = std::partition_point(tails.begin(), tails.end(), [&](const EndKey& tail) {
        return length + tail.length <= f.range_limit;
      });
      for (auto at = fitting; at != tails.begin();) {
        const EndKey& tail = *--at;
        if (head_net + tail.best_net_up_to_here <= found.cutoff()) break;
        if (++joins % kLabelsPerCheck == 0 && deadline.expired()) {
          stopped = true;
          return;
        }
        const double value = head.profit + tail.profit - length_weight * (length + tail.length) - mu;
        if (value <= found.cutoff()) continue;
        if ((ng.translate(arc.head, tail.memory, head.node) & head.memory) != 0) continue;
        const CutMemory& tail_cuts = ends.labels[static_cast<std::size_t>(tail.label)].cuts;
        found.offer(value - cuts.charge(head.cuts.both(tail_cuts)), static_cast<int>(s_index), tail.label);
      }
    }
  }
}

// What a branch-and-price node asks of its routes (all empty at the root: no restriction).
struct NodeRestrictions {
  std::vector<char> allowed;      // per local node, 0: on no route (its row's right-hand side is 0)
  std::vector<char> covered;      // per local node, 1: on some route (its row is an equality)
  std::vector<char> arc_allowed;  // per arc of the formulation, 0: on no route
};

// The ng-routes of largest reduced profit Σ profit_i − length_weight·length − μ (length_weight is 0
// for the score bound, 1 for the distance bound). Exact rounds label from both depots
// up to half the range and join the halves; heuristic rounds (`labels_per_node` > 0) label forward
// only, keeping that many labels per node, and are never complete. Only routes `restrictions`
// allow are priced.
Pricing price(const TopFormulation& f, const Neighbourhoods& ng, const std::vector<double>& profit,
              const CutPrices& cuts, double mu, double length_weight, bool shortcuts, int labels_per_node,
              const RouteBoundOptions& options,
              const NodeRestrictions& restrictions, const Deadline& deadline) {
  const std::vector<char>& allowed = restrictions.allowed;
  const std::vector<char>& arc_allowed = restrictions.arc_allowed;
  // Leaving a target out of a route may need an arc a restriction forbids: with arc restrictions
  // every allowed target is priced, whatever its reduced profit.
  const bool skip_unprofitable = shortcuts && arc_allowed.empty();
  Pricing result;
  const int end = f.end_node();
  std::vector<char> candidate(static_cast<std::size_t>(end + 1), 0);
  for (int t = 1; t <= f.num_targets(); ++t) {
    const auto at = static_cast<std::size_t>(t);
    candidate[at] = (!skip_unprofitable || profit[at] > kZeroProfit) && (allowed.empty() || allowed[at]);
  }
  ImprovingRoutes found(options.columns_per_round);
  const bool bidirectional = labels_per_node == 0 && options.bidirectional;
  const Distance half = bidirectional ? 0.5 * f.range_limit : kInfinity;
  const Labelling starts = grow_labels(f, ng, profit, cuts, mu, length_weight, candidate, arc_allowed,
                                       PathSide::from_start, half, labels_per_node, options.label_limit, deadline,
                                       found);
  result.labels = static_cast<long long>(starts.labels.size());
  if (starts.stopped) return result;
  Labelling ends;
  if (bidirectional) {
    ends = grow_labels(f, ng, profit, cuts, mu, length_weight, candidate, arc_allowed, PathSide::to_end, half, 0,
                       options.label_limit - result.labels, deadline, found);
    result.labels += static_cast<long long>(ends.labels.size());
    if (ends.stopped) return result;
    bool stopped = false;
    join_halves(f, ng, cuts, mu, length_weight, half, arc_allowed, starts, ends, deadline, found, stopped);
    if (stopped) return result;
  }
  result.complete = !starts.truncated;
  result.best = found.best();
  for (const auto& route : found.best_first()) {
    result.routes.push_back(joined_route(starts.labels, route.from_start, ends.labels, route.to_end));
  }
  return result;
}

bool is_elementary(const std::vector<int>& route) {
  std::vector<int> sorted = route;
  std::sort(sorted.begin(), sorted.end());
  return std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end();
}

bool all_elementary(const std::vector<const std::vector<int>*>& routes) {
  return std::all_of(routes.begin(), routes.end(), [](const auto* r) { return is_elementary(*r); });
}

// The score bound's policy: max Σ_r p(r) λ_r, whose duals bound the score from above; the bound
// falls as pricing goes on.
struct ScorePolicy {
  using Bound = ScoreBound;
  // Pricing ignores the length: any order of a route's targets costs the same.
  static constexpr double kLengthWeight = 0.0;
  static constexpr double kStartBound = kInfinity;
  static constexpr bool kSubsetRowCuts = true;

  RouteModel::Shape shape(const TopFormulation& f) const {
    RouteModel::Shape shape;
    shape.targets = f.num_targets();
    shape.fleet = f.uavs;
    return shape;
  }
  double value(const RouteModel& master) const { return -master.lp_cost(); }
  double sigma(const RouteModel&) const { return 1.0; }  // the score is the objective itself
  double lagrangian(double sigma, double dual_total, double fleet_term) const {
    (void)sigma;
    return dual_total + fleet_term;
  }
  static bool improves(double candidate, double bound) { return candidate < bound; }
  static bool reached_stop(double bound, const RouteBoundOptions& options) { return bound < options.stop_below; }
  // Nothing can be visited: every solution scores 0, and none scores more.
  double without_targets() const { return 0.0; }
};

// The distance bound's policy: min Σ_r d(r) λ_r with a score row Σ_r p(r) λ_r >= min_score, whose
// duals bound the distance from below; the bound rises as pricing goes on.
struct DistancePolicy {
  using Bound = DistanceBound;
  static constexpr double kLengthWeight = 1.0;
  static constexpr double kStartBound = -kInfinity;
  static constexpr bool kSubsetRowCuts = false;
  Score min_score = 0;

  RouteModel::Shape shape(const TopFormulation& f) const {
    RouteModel::Shape shape;
    shape.targets = f.num_targets();
    shape.fleet = f.uavs;
    shape.score_weight = 0.0;
    shape.length_weight = 1.0;
    shape.min_score = static_cast<double>(min_score);
    return shape;
  }
  double value(const RouteModel& master) const { return master.lp_cost(); }
  double sigma(const RouteModel& master) const { return master.score_dual(); }
  double lagrangian(double sigma, double dual_total, double fleet_term) const {
    return sigma * static_cast<double>(min_score) - dual_total - fleet_term;
  }
  static bool improves(double candidate, double bound) { return candidate > bound; }
  static bool reached_stop(double bound, const RouteBoundOptions& options) { return bound >= options.stop_above; }
  // Nothing can be visited: every solution flies 0, and only a score of 0 is reachable.
  double without_targets() const { return min_score > 0 ? kInfinity : 0.0; }
};

// Routes an LP solution uses, with their values.
using UsedColumns = std::vector<std::pair<const std::vector<int>*, double>>;

// The restricted master: a RouteModel with one column per distinct target multiset.
template <class Policy>
class Master {
 public:
  // `slack_cost` > 0: rows may be covered, and routes beyond the fleet bought, at that cost
  // without a route (RouteModel::Shape).
  Master(const TopFormulation& f, const Policy& policy, double slack_cost = 0.0)
      : f_(f), policy_(policy), model_(with_slack(policy.shape(f), slack_cost)),
        length_(flat_size(f.end_node() + 1, f.end_node() + 1), kInfinity),
        arc_of_(flat_size(f.end_node() + 1, f.end_node() + 1), -1) {
    for (std::size_t a = 0; a < f.arcs.size(); ++a) {
      const Arc& arc = f.arcs[a];
      length_[flat_index(arc.tail, arc.head, f.end_node() + 1)] = arc.length;
      arc_of_[flat_index(arc.tail, arc.head, f.end_node() + 1)] = static_cast<int>(a);
    }
  }

  // The arc from `tail` to `head` (-1: none).
  int arc(int tail, int head) const { return arc_of_[flat_index(tail, head, f_.end_node() + 1)]; }

  // From now on only routes `restrictions` allow are usable (nullptr: every route). A route whose
  // target set has a column is not added again, but while that column's order is unusable a
  // usable order of the same targets takes its place.
  void restrict_routes(const NodeRestrictions* restrictions) {
    restrictions_ = restrictions;
    for (std::size_t c = 0; c < routes_.size(); ++c) model_.set_route_usable(static_cast<int>(c), usable(routes_[c]));
  }

  // Adds the route unless the master has one with the same targets; true when added. When the
  // length is priced, a shorter ordering of a set it has replaces that column's route and cost.
  bool add(const std::vector<int>& route) {
    if (route.empty()) return false;
    const std::vector<int> coefficients = cut_coefficients(route);
    const std::vector<int> key = column_key(route, coefficients);
    const auto [known, inserted] = column_of_.try_emplace(key, static_cast<int>(routes_.size()));
    if (!inserted) {
      auto& existing = routes_[static_cast<std::size_t>(known->second)];
      if (restrictions_ != nullptr && !usable(existing) && usable(route)) {
        existing = route;
        model_.set_route_usable(known->second, true);
        return true;
      }
      if (Policy::kLengthWeight == 0.0) return false;
      const Distance length = route_length(route);
      const int column = known->second;
      if (!(length < model_.column(column).length - kImprovingProfit)) return false;
      model_.set_length(column, length);
      routes_[static_cast<std::size_t>(column)] = route;
      return true;
    }
    std::vector<int> rows;
    double score = 0.0;
    for (const int t : route) {
      rows.push_back(t - 1);
      score += static_cast<double>(f_.score[static_cast<std::size_t>(t)]);
    }
    std::sort(rows.begin(), rows.end());
    const Distance length = Policy::kLengthWeight == 0.0 ? 0.0 : route_length(route);
    std::vector<std::pair<int, double>> cut_entries;
    for (std::size_t k = 0; k < coefficients.size(); ++k) {
      if (coefficients[k] > 0) cut_entries.emplace_back(static_cast<int>(k), static_cast<double>(coefficients[k]));
    }
    const int column = model_.add_route(std::move(rows), score, length, std::move(cut_entries));
    routes_.push_back(route);
    if (restrictions_ != nullptr && !usable(route)) model_.set_route_usable(column, false);
    return true;
  }

  // The route flies within the range.
  bool fits(const std::vector<int>& route) const { return route_length(route) <= f_.range_limit; }

  // The subset-row cut Σ_r α(r) λ_r <= 1 joins the LP.
  void add_cut(const SubsetRow& cut) {
    std::vector<double> coefficients;
    coefficients.reserve(routes_.size());
    for (const auto& route : routes_) coefficients.push_back(static_cast<double>(subset_row_coefficient(cut, route)));
    model_.add_cut_row(coefficients, 1.0);
    cuts_.push_back(cut);
    if (order_matters(cut)) rebuild_column_keys();  // the keys hold its coefficient
  }
  const std::vector<SubsetRow>& cuts() const { return cuts_; }
  double cut_dual(int cut) const { return model_.cut_dual(cut); }

  // Σ_{i∈r} profit_i − length_weight·length(r) − μ of a route under the given reduced profits, less
  // the cut duals it is charged.
  double reduced_profit(const std::vector<int>& route, const std::vector<double>& profit, const CutPrices& cuts,
                        double mu) const {
    double value = -mu;
    CutMemory parity;
    for (const int t : route) value += profit[static_cast<std::size_t>(t)] - cuts.visit(t, parity);
    if (Policy::kLengthWeight != 0.0) value -= Policy::kLengthWeight * route_length(route);
    return value;
  }

  // False when the LP is not proven optimal (also when the deadline cut it short).
  bool solve(const Deadline& deadline) { return model_.solve_lp(deadline); }

  double value() const { return policy_.value(model_); }
  // Duals of the target rows (π), the fleet row (μ) and the weight of the score (σ).
  double target_dual(int target) const { return model_.target_dual(target - 1); }
  double fleet_dual() const { return model_.fleet_dual(); }
  double score_dual() const { return policy_.sigma(model_); }
  int columns() const { return static_cast<int>(routes_.size()); }
  // Drops every column that visits a target twice: after the ng-sets grew, pricing regenerates
  // those that are still ng-routes.
  void drop_non_elementary() {
    std::vector<int> doomed;
    for (std::size_t c = 0; c < routes_.size(); ++c) {
      if (!is_elementary(routes_[c])) doomed.push_back(static_cast<int>(c));
    }
    if (doomed.empty()) return;
    model_.remove_routes(doomed);
    for (auto it = doomed.rbegin(); it != doomed.rend(); ++it) routes_.erase(routes_.begin() + *it);
    rebuild_column_keys();  // the columns after each dropped one moved down
  }
  // Bounds on how often the LP covers `target` (branch-and-price's restrictions).
  void restrict_target(int target, double lower, double upper) {
    model_.set_target_row_bounds(target - 1, lower, upper);
  }
  const std::vector<std::vector<int>>& routes() const { return routes_; }
  const double* values() const { return model_.lp_values(); }
  double slack() const { return model_.slack_value(); }

  UsedColumns used_columns() const {
    UsedColumns used;
    const double* values = model_.lp_values();
    for (std::size_t c = 0; c < routes_.size(); ++c) {
      if (values[c] > kUsedColumn) used.emplace_back(&routes_[c], values[c]);
    }
    return used;
  }

  // Routes the LP solution uses.
  std::vector<const std::vector<int>*> used_routes() const {
    std::vector<const std::vector<int>*> used;
    for (const auto& [route, value] : used_columns()) used.push_back(route);
    return used;
  }

 private:
  // The route's coefficient in each cut, in the order of the cuts.
  std::vector<int> cut_coefficients(const std::vector<int>& route) const {
    std::vector<int> coefficients;
    coefficients.reserve(cuts_.size());
    for (const SubsetRow& cut : cuts_) coefficients.push_back(subset_row_coefficient(cut, route));
    return coefficients;
  }
  // A cut whose memory misses a target may charge two orders of the same targets differently.
  bool order_matters(const SubsetRow& cut) const { return static_cast<int>(cut.memory.size()) < f_.num_targets(); }
  // A column's targets (a multiset) and its coefficients in the cuts where the order matters: the
  // order that pays less must not be turned away as known. Elsewhere the multiset decides them.
  std::vector<int> column_key(const std::vector<int>& route, const std::vector<int>& coefficients) const {
    std::vector<int> key = route;
    std::sort(key.begin(), key.end());
    for (std::size_t k = 0; k < cuts_.size(); ++k) {
      if (!order_matters(cuts_[k])) continue;
      key.push_back(-1 - static_cast<int>(k));  // never a target: keeps the parts apart
      key.push_back(coefficients[k]);
    }
    return key;
  }
  void rebuild_column_keys() {
    // Without a cut whose order matters the keys are the multisets: no coefficient is needed.
    const bool ordered =
        std::any_of(cuts_.begin(), cuts_.end(), [&](const SubsetRow& cut) { return order_matters(cut); });
    column_of_.clear();
    for (std::size_t c = 0; c < routes_.size(); ++c) {
      const std::vector<int> coefficients = ordered ? cut_coefficients(routes_[c]) : std::vector<int>{};
      column_of_.emplace(column_key(routes_[c], coefficients), static_cast<int>(c));
    }
  }
  static RouteModel::Shape with_slack(RouteModel::Shape shape, double slack_cost) {
    shape.slack_cost = slack_cost;
    return shape;
  }
  // Every target and every arc of the route is allowed.
  bool usable(const std::vector<int>& route) const {
    if (restrictions_ == nullptr) return true;
    int at = 0;
    for (std::size_t k = 0; k <= route.size(); ++k) {
      const int next = k < route.size() ? route[k] : f_.end_node();
      const auto& allowed = restrictions_->allowed;
      if (k < route.size() && !allowed.empty() && !allowed[static_cast<std::size_t>(next)]) return false;
      const int a = arc(at, next);
      if (a < 0 || (!restrictions_->arc_allowed.empty() && !restrictions_->arc_allowed[static_cast<std::size_t>(a)])) {
        return false;
      }
      at = next;
    }
    return true;
  }
  Distance route_length(const std::vector<int>& route) const {
    const auto nodes = static_cast<std::size_t>(f_.end_node() + 1);
    Distance total = 0.0;
    int at = 0;
    for (const int t : route) {
      total += length_[static_cast<std::size_t>(at) * nodes + static_cast<std::size_t>(t)];
      at = t;
    }
    return total + length_[static_cast<std::size_t>(at) * nodes + static_cast<std::size_t>(f_.end_node())];
  }

  const TopFormulation& f_;
  Policy policy_;
  RouteModel model_;
  std::vector<Distance> length_;  // arc lengths by (tail, head); +infinity where there is no arc
  std::vector<int> arc_of_;       // arc indices by (tail, head); -1 where there is no arc
  const NodeRestrictions* restrictions_ = nullptr;
  std::map<std::vector<int>, int> column_of_;  // column_key -> column
  std::vector<std::vector<int>> routes_;
  std::vector<SubsetRow> cuts_;  // subset-row cuts, in the order of their rows
};

// Grows the ng-sets on the cycles of the used non-elementary routes: every target strictly between
// two visits of t gets t into its neighbourhood. Returns how many sets grew.
int grow_on_cycles(const std::vector<const std::vector<int>*>& used, Neighbourhoods& ng) {
  int grown = 0;
  for (const std::vector<int>* route : used) {
    for (std::size_t first = 0; first < route->size(); ++first) {
      for (std::size_t again = first + 1; again < route->size(); ++again) {
        if ((*route)[again] != (*route)[first]) continue;
        for (std::size_t between = first + 1; between < again; ++between) {
          if (ng.add((*route)[between], (*route)[first])) ++grown;
        }
        break;
      }
    }
  }
  return grown;
}

// The keys both bounds write; `stop_key` names the stop the bound was run against.
nlohmann::json column_generation_json(const ColumnGeneration& run, double bound, const char* stop_key, bool distance) {
  return {{"bound", std::isfinite(bound) ? nlohmann::json(bound) : nlohmann::json(nullptr)},
          {"converged", run.converged},
          {stop_key, run.reached_stop},
          {"elementary", run.elementary},
          {"lp_value", run.lp_value},
          {"rounds", run.rounds},
          {"heuristic_rounds", run.heuristic_rounds},
          {"smoothed_rounds", run.smoothed_rounds},
          {"columns", run.columns},
          {"neighbourhood_growths", run.neighbourhood_growths},
          {"labels", run.labels},
          {"stopped", run.stopped},
          {"distance", distance},
          {"score_dual", run.score_dual},
          {"time_s", run.time_s}};
}

// A dual point of the route LP: π per local node (0 at the depots), the reduced profits σ p − π
// they give, the cut duals, Σ_i rhs_i π_i + Σ_k cut duals, μ and σ.
struct DualPoint {
  std::vector<double> duals;
  std::vector<double> profit;
  std::vector<double> cut_duals;
  double dual_total = 0.0;
  double mu = 0.0;
  double sigma = 0.0;
};

// The cuts of positive dual at a point, as pricing charges them.
CutPrices cut_prices(const std::vector<SubsetRow>& cuts, const DualPoint& point, int nodes) {
  CutPrices prices;
  prices.sigma = point.cut_duals;
  for (std::size_t k = 0; k < cuts.size(); ++k) {
    if (point.cut_duals[k] <= kZeroProfit) continue;
    if (prices.of_node.empty()) {
      prices.of_node.resize(static_cast<std::size_t>(nodes));
      prices.kept_at.resize(static_cast<std::size_t>(nodes));
    }
    for (const int t : cuts[k].triple) prices.of_node[static_cast<std::size_t>(t)].push_back(static_cast<int>(k));
    for (const int t : cuts[k].memory) prices.kept_at[static_cast<std::size_t>(t)].set(static_cast<int>(k));
  }
  return prices;
}

// The memory a new cut needs to keep the coefficient ⌊|r ∩ S| / 2⌋ of every route the LP solution
// uses: the triple and each target a route passes between the two visits of a pair it is charged
// for (the first and second visit, the third and fourth, ...). Without `limited`, every target.
std::vector<int> cut_memory(const std::array<int, 3>& triple, const UsedColumns& used, int targets, bool limited) {
  std::vector<char> kept(static_cast<std::size_t>(targets + 1), limited ? 0 : 1);
  for (const int t : triple) kept[static_cast<std::size_t>(t)] = 1;
  const auto in_triple = [&](int t) { return std::find(triple.begin(), triple.end(), t) != triple.end(); };
  if (limited) {
    for (const auto& [route, value] : used) {
      std::size_t opened = route->size();  // the position of a visit waiting for its pair
      for (std::size_t k = 0; k < route->size(); ++k) {
        if (!in_triple((*route)[k])) continue;
        if (opened == route->size()) {
          opened = k;
          continue;
        }
        for (std::size_t between = opened + 1; between < k; ++between) {
          kept[static_cast<std::size_t>((*route)[between])] = 1;
        }
        opened = route->size();
      }
    }
  }
  std::vector<int> memory;
  for (int t = 1; t <= targets; ++t) {
    if (kept[static_cast<std::size_t>(t)]) memory.push_back(t);
  }
  return memory;
}

// The subset-row cuts over target triples the LP solution violates most with every target in
// memory, most violated first, at most `limit` of them. Only triples of targets on fractionally
// used routes are tried: with elementary routes (the LP solution separation runs on) every target
// of a violated triple is on one, since an integral route through any of them leaves it no other
// route.
std::vector<std::array<int, 3>> violated_subset_rows(const UsedColumns& used, int targets, int limit,
                                                     const Deadline& deadline) {
  std::vector<int> candidate_of(static_cast<std::size_t>(targets + 1), -1);
  std::vector<int> candidates;
  for (const auto& [route, value] : used) {
    if (value >= 1.0 - kUsedColumn) continue;
    for (const int t : *route) {
      if (candidate_of[static_cast<std::size_t>(t)] < 0) {
        candidate_of[static_cast<std::size_t>(t)] = static_cast<int>(candidates.size());
        candidates.push_back(t);
      }
    }
  }
  std::sort(candidates.begin(), candidates.end());
  for (std::size_t c = 0; c < candidates.size(); ++c) {
    candidate_of[static_cast<std::size_t>(candidates[c])] = static_cast<int>(c);
  }
  // visits[c][r]: how often used route r visits candidate c (rows contiguous over routes).
  const std::size_t routes = used.size();
  std::vector<std::vector<unsigned char>> visits(candidates.size(), std::vector<unsigned char>(routes, 0));
  std::vector<double> value(routes);
  for (std::size_t r = 0; r < routes; ++r) {
    value[r] = used[r].second;
    for (const int t : *used[r].first) {
      const int c = candidate_of[static_cast<std::size_t>(t)];
      if (c >= 0) ++visits[static_cast<std::size_t>(c)][r];
    }
  }
  std::vector<std::pair<double, std::array<int, 3>>> violated;
  const std::size_t n = candidates.size();
  for (std::size_t a = 0; a < n; ++a) {
    if (deadline.expired()) return {};
    for (std::size_t b = a + 1; b < n; ++b) {
      for (std::size_t c = b + 1; c < n; ++c) {
        double lhs = 0.0;
        for (std::size_t r = 0; r < routes; ++r) {
          lhs += value[r] * static_cast<double>((visits[a][r] + visits[b][r] + visits[c][r]) / 2);
        }
        if (lhs <= 1.0 + kMinCutViolation) continue;
        violated.emplace_back(lhs, std::array<int, 3>{candidates[a], candidates[b], candidates[c]});
      }
    }
  }
  std::sort(violated.begin(), violated.end(), [](const auto& x, const auto& y) { return x.first > y.first; });
  std::vector<std::array<int, 3>> chosen;
  for (std::size_t k = 0; k < violated.size() && static_cast<int>(chosen.size()) < limit; ++k) {
    chosen.push_back(violated[k].second);
  }
  return chosen;
}

// The cuts to add next, at most `limit`: the most violated triples with the memory the LP solution
// needs. A triple the master has is added again only when that memory is more than it has (the LP
// satisfies the row it has, so its memory missed a stretch), with both memories.
std::vector<SubsetRow> new_subset_rows(const std::vector<SubsetRow>& known, const UsedColumns& used, int targets,
                                       int limit, bool limited, const Deadline& deadline) {
  std::vector<SubsetRow> chosen;
  for (const auto& triple : violated_subset_rows(used, targets, static_cast<int>(known.size()) + limit, deadline)) {
    if (static_cast<int>(chosen.size()) >= limit) break;
    SubsetRow cut{triple, cut_memory(triple, used, targets, limited)};
    bool has_it = false;
    for (const SubsetRow& old : known) {
      if (old.triple != triple) continue;
      std::vector<int> both;
      std::set_union(old.memory.begin(), old.memory.end(), cut.memory.begin(), cut.memory.end(),
                     std::back_inserter(both));
      has_it = has_it || both.size() == old.memory.size();
      cut.memory = std::move(both);
    }
    if (!has_it) chosen.push_back(std::move(cut));
  }
  return chosen;
}

// α·centre + (1 − α)·current: every part is linear in the duals.
DualPoint mixed(const DualPoint& centre, const DualPoint& current, double alpha) {
  const auto mix = [alpha](double c, double x) { return alpha * c + (1.0 - alpha) * x; };
  DualPoint point = current;
  for (std::size_t v = 0; v < point.duals.size(); ++v) {
    point.duals[v] = mix(centre.duals[v], current.duals[v]);
    point.profit[v] = mix(centre.profit[v], current.profit[v]);
  }
  for (std::size_t k = 0; k < point.cut_duals.size(); ++k) {
    point.cut_duals[k] = mix(centre.cut_duals[k], current.cut_duals[k]);
  }
  point.dual_total = mix(centre.dual_total, current.dual_total);
  point.mu = mix(centre.mu, current.mu);
  point.sigma = mix(centre.sigma, current.sigma);
  return point;
}

// Column generation on the master as it stands, with the ng-sets as they stand (both change):
// until the LP is optimal over the ng-routes the restrictions allow with an elementary solution,
// the ng-sets are full, the bound meets the options' stop or the deadline comes. `result.bound`
// on entry is kept unless a round proves a better one.
template <class Policy>
void run_column_generation(const TopFormulation& f, const Policy& policy, const RouteBoundOptions& options,
                           const NodeRestrictions& restrictions, bool shortcuts, Master<Policy>& master,
                           Neighbourhoods& ng, const Deadline& deadline, typename Policy::Bound& result) {
  const int targets = f.num_targets();
  DualPoint current;  // the master's duals
  current.duals.assign(static_cast<std::size_t>(f.end_node() + 1), 0.0);
  current.profit = current.duals;
  const auto row_rhs = [&](int t) {
    return restrictions.allowed.empty() || restrictions.allowed[static_cast<std::size_t>(t)] ? 1.0 : 0.0;
  };
  // Smoothing (Wentges 1997): exact pricing at a point between the duals of the best bound so far
  // (the centre) and the master's, which swing from round to round while the bound tails off.
  // Every point priced exactly gives a valid bound; a round that finds no route improving at the
  // master's duals (a mispricing) moves the next point towards them, and only a round priced at
  // the master's duals themselves can end the run.
  std::optional<DualPoint> centre;
  double centre_bound = Policy::kStartBound;
  int mispricings = 0;
  bool unsmoothed_next = false;  // the last smoothed round could not finish: price at π
  // α < 1, or a mixed point would never move off the centre (MipParams checks users' values).
  const double smoothing = std::clamp(options.dual_smoothing, 0.0, 0.99);

  while (!deadline.expired()) {
    if (!master.solve(deadline)) {
      result.stopped = true;
      break;
    }
    result.lp_value = master.value();
    if (result.lp_value >= options.stop_at_lp && all_elementary(master.used_routes())) {
      result.reached_lp = true;
      break;
    }
    current.sigma = master.score_dual();
    current.dual_total = 0.0;
    for (int t = 1; t <= targets; ++t) {
      const auto at = static_cast<std::size_t>(t);
      current.duals[at] = master.target_dual(t);
      current.profit[at] = current.sigma * static_cast<double>(f.score[at]) - current.duals[at];
      current.dual_total += row_rhs(t) * current.duals[at];
    }
    current.cut_duals.resize(master.cuts().size());
    for (std::size_t k = 0; k < current.cut_duals.size(); ++k) {
      current.cut_duals[k] = master.cut_dual(static_cast<int>(k));
      current.dual_total += current.cut_duals[k];  // every cut's right-hand side is 1
    }
    current.mu = master.fleet_dual();
    const CutPrices current_cuts = cut_prices(master.cuts(), current, f.end_node() + 1);
    // A quick heuristic round first; the exact one only when it finds nothing.
    Pricing pricing;
    if (options.heuristic_labels_per_node > 0) {
      pricing = price(f, ng, current.profit, current_cuts, current.mu, Policy::kLengthWeight, shortcuts,
                      options.heuristic_labels_per_node, options, restrictions, deadline);
      ++result.heuristic_rounds;
      result.labels += pricing.labels;
      int added = 0;
      for (const auto& route : pricing.routes) added += master.add(route) ? 1 : 0;
      if (added > 0) continue;
      if (deadline.expired()) break;
    }
    double alpha = centre && !unsmoothed_next ? smoothing - mispricings * (1.0 - smoothing) : 0.0;
    if (alpha < kNegligibleWeight) alpha = 0.0;  // rounding of α − k(1 − α) is not a mix
    unsmoothed_next = false;
    const DualPoint priced_at = alpha > 0.0 ? mixed(*centre, current, alpha) : current;
    pricing = price(f, ng, priced_at.profit, cut_prices(master.cuts(), priced_at, f.end_node() + 1), priced_at.mu,
                    Policy::kLengthWeight, shortcuts, 0, options, restrictions, deadline);
    ++result.rounds;
    result.labels += pricing.labels;
    if (!pricing.complete) {
      // A mixed point may need more labels than the master's duals do: try those before giving up.
      if (alpha > 0.0 && !deadline.expired()) {
        unsmoothed_next = true;
        continue;
      }
      result.stopped = true;
      break;
    }
    // The duals, with μ raised by the best reduced profit, are feasible for the dual of the full
    // route LP: their objective bounds every solution's score (or distance, from below). Pricing
    // prunes what cannot beat kImprovingProfit, so the best it reports is exact only above that:
    // μ is raised by at least that much.
    const double raised_mu = priced_at.mu + std::max(kImprovingProfit, pricing.best);
    const double fleet_term = static_cast<double>(f.uavs) * raised_mu;
    const double lagrangian = policy.lagrangian(priced_at.sigma, priced_at.dual_total, fleet_term);
    if (Policy::improves(lagrangian, result.bound)) result.bound = lagrangian;
    if (options.on_round) options.on_round(result.rounds, result.bound);
    // The point without its cut duals, each folded into π by halves over its triple: a route's
    // charge σ⌊|r ∩ S| / 2⌋ is at most σ|r ∩ S| / 2, so every reduced profit stays at most 0.
    std::vector<double> folded = priced_at.duals;
    double folded_total = priced_at.dual_total;
    for (std::size_t k = 0; k < priced_at.cut_duals.size(); ++k) {
      folded_total -= priced_at.cut_duals[k];
      for (const int t : master.cuts()[k].triple) {
        folded[static_cast<std::size_t>(t)] += 0.5 * priced_at.cut_duals[k];
        folded_total += row_rhs(t) * 0.5 * priced_at.cut_duals[k];
      }
    }
    const double point_bound = policy.lagrangian(priced_at.sigma, folded_total, fleet_term);
    if (std::isnan(result.dual_point_bound) || Policy::improves(point_bound, result.dual_point_bound)) {
      result.dual_point_bound = point_bound;
      result.target_duals = std::move(folded);
      result.fleet_dual = raised_mu;
      result.score_dual = priced_at.sigma;
    }
    if (!centre || Policy::improves(lagrangian, centre_bound)) {
      centre = priced_at;
      centre_bound = lagrangian;
    }
    if (Policy::reached_stop(result.bound, options)) {
      result.reached_stop = true;
      break;
    }
    int added = 0;
    bool improving = false;
    for (const auto& route : pricing.routes) {
      // A route the master already has improves nothing, whatever its rounding says.
      if (!master.add(route)) continue;
      ++added;
      improving =
          improving || master.reduced_profit(route, current.profit, current_cuts, current.mu) > kImprovingProfit;
    }
    if (alpha > 0.0) {
      ++result.smoothed_rounds;
      mispricings = improving ? 0 : mispricings + 1;
      continue;
    }
    mispricings = 0;
    if (added > 0) continue;
    // No improving route left: the LP is optimal over ng-routes. Make it elementary if it is not.
    const auto used = master.used_routes();
    if (all_elementary(used)) {
      result.converged = result.elementary = true;
      break;
    }
    const int grown = grow_on_cycles(used, ng);
    result.neighbourhood_growths += grown;
    if (grown == 0) {
      // The ng-sets are full: the bound stays that of the ng-route relaxation.
      result.converged = true;
      break;
    }
    master.drop_non_elementary();
  }
}

// A cut given from outside, as the master needs it (else std::invalid_argument).
const SubsetRow& checked_cut(const SubsetRow& cut, int targets) {
  const auto& [a, b, c] = cut.triple;
  const bool distinct = a != b && b != c && a != c;
  const bool in_range =
      std::all_of(cut.memory.begin(), cut.memory.end(), [&](int t) { return t >= 1 && t <= targets; });
  const bool holds_triple = std::all_of(cut.triple.begin(), cut.triple.end(), [&](int t) {
    return std::binary_search(cut.memory.begin(), cut.memory.end(), t);
  });
  if (!distinct || !in_range || !std::is_sorted(cut.memory.begin(), cut.memory.end()) || !holds_triple) {
    throw std::invalid_argument("a subset-row cut needs three distinct targets and a sorted memory holding them");
  }
  return cut;
}

// Column generation for either bound.
template <class Policy>
typename Policy::Bound generate_columns(const TopFormulation& f, const std::vector<std::vector<int>>& start_routes,
                                        const Policy& policy, const RouteBoundOptions& options,
                                        const Deadline& deadline) {
  const auto started = std::chrono::steady_clock::now();
  typename Policy::Bound result;
  result.bound = Policy::kStartBound;
  const int targets = f.num_targets();
  if (targets == 0) {
    result.converged = result.elementary = true;
    result.target_duals.assign(static_cast<std::size_t>(f.end_node() + 1), 0.0);
    result.bound = result.dual_point_bound = policy.without_targets();
    return result;
  }
  Master<Policy> master(f, policy);
  // Without the triangle inequality a target may be reachable only on a longer route: its own
  // route is no column then (an LP solution using it would be no solution).
  for (int t = 1; t <= targets; ++t) {
    if (master.fits({t})) master.add({t});
  }
  for (const auto& route : start_routes) master.add(route);
  if constexpr (Policy::kSubsetRowCuts) {
    for (const SubsetRow& cut : options.start_cuts) master.add_cut(checked_cut(cut, targets));
  }
  Neighbourhoods ng(f, options.initial_neighbourhood, options.max_neighbourhood);
  const bool shortcuts = shortcuts_hold(f);
  run_column_generation(f, policy, options, NodeRestrictions{}, shortcuts, master, ng, deadline, result);
  if constexpr (Policy::kSubsetRowCuts) {
    // Cut the elementary LP optimum off and price again, while cuts are found and allowed.
    const int most = std::clamp(options.subset_row_cuts, 0, RouteBoundOptions::kMaxSubsetRowCuts);
    if (static_cast<int>(options.start_cuts.size()) > most) throw std::invalid_argument("more start cuts than allowed");
    while (result.converged && result.elementary && !result.reached_stop && !deadline.expired() &&
           static_cast<int>(master.cuts().size()) < most) {
      const int room = most - static_cast<int>(master.cuts().size());
      const UsedColumns used = master.used_columns();
      const int limit = std::min(room, std::max(1, options.cuts_per_round));
      const auto found = new_subset_rows(master.cuts(), used, targets, limit, options.limited_memory_cuts, deadline);
      if (found.empty()) break;
      if (result.cut_rounds == 0) result.bound_before_cuts = result.bound;
      for (const SubsetRow& cut : found) master.add_cut(cut);
      ++result.cut_rounds;
      result.converged = result.elementary = false;
      run_column_generation(f, policy, options, NodeRestrictions{}, shortcuts, master, ng, deadline, result);
    }
    result.subset_rows = master.cuts();
  }
  if (!result.converged && !result.reached_stop) result.stopped = true;
  result.columns = master.columns();
  result.master_routes = master.routes();
  result.neighbourhoods = ng.members();
  result.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return result;
}

// The reduced profits σ p_i − π_i under a dual point.
RoutePrices prices_of(const TopFormulation& f, const ColumnGeneration& run, double sigma, double length_weight) {
  RoutePrices prices;
  prices.profit.assign(static_cast<std::size_t>(f.end_node() + 1), 0.0);
  for (int t = 1; t <= f.num_targets() && static_cast<std::size_t>(t) < run.target_duals.size(); ++t) {
    prices.profit[static_cast<std::size_t>(t)] =
        sigma * static_cast<double>(f.score[static_cast<std::size_t>(t)]) - run.target_duals[static_cast<std::size_t>(t)];
  }
  prices.fleet = run.fleet_dual;
  prices.length_weight = length_weight;
  return prices;
}

}  // namespace

int subset_row_coefficient(const SubsetRow& cut, const std::vector<int>& route) {
  const auto holds = [](const auto& set, int t) { return std::find(set.begin(), set.end(), t) != set.end(); };
  int coefficient = 0;
  bool odd = false;  // visits of the triple since the stretch within the memory began
  for (const int t : route) {
    if (holds(cut.triple, t)) {
      coefficient += odd ? 1 : 0;
      odd = !odd;
    } else if (!std::binary_search(cut.memory.begin(), cut.memory.end(), t)) {
      odd = false;
    }
  }
  return coefficient;
}

nlohmann::json ScoreBound::to_json() const {
  nlohmann::json json = column_generation_json(*this, bound, "reached_stop_below", false);
  json["subset_row_cuts"] = subset_rows.size();
  json["cut_rounds"] = cut_rounds;
  // How many targets a cut remembers on average (its triple included).
  double memory = 0.0;
  for (const SubsetRow& cut : subset_rows) memory += static_cast<double>(cut.memory.size());
  json["cut_memory_mean"] =
      subset_rows.empty() ? nlohmann::json(nullptr) : nlohmann::json(memory / static_cast<double>(subset_rows.size()));
  json["bound_before_cuts"] =
      std::isfinite(bound_before_cuts) ? nlohmann::json(bound_before_cuts) : nlohmann::json(nullptr);
  return json;
}
nlohmann::json DistanceBound::to_json() const {
  return column_generation_json(*this, bound, "reached_stop_above", true);
}

ScoreBound compute_score_bound(const TopFormulation& f, const std::vector<std::vector<int>>& start_routes,
                               const RouteBoundOptions& options, const Deadline& deadline) {
  return generate_columns(f, start_routes, ScorePolicy{}, options, deadline);
}

DistanceBound compute_distance_bound(const TopFormulation& f, const std::vector<std::vector<int>>& start_routes,
                                     Score min_score, const RouteBoundOptions& options, const Deadline& deadline) {
  return generate_columns(f, start_routes, DistancePolicy{min_score}, options, deadline);
}

namespace {

// A branch-and-price node: its decisions and the bound its parent left it.
struct BranchNode {
  double bound = kInfinity;
  int depth = 0;
  std::vector<int> forbidden;       // targets on no route
  std::vector<int> covered;         // targets on some route
  std::vector<int> forbidden_arcs;  // arcs between targets on no route
  std::vector<int> required_arcs;   // arcs between targets on some route
};

// Heap order: best bound on top, the deeper first among equal bounds (it closes sooner).
struct LowerBound {
  bool operator()(const BranchNode& a, const BranchNode& b) const {
    return a.bound < b.bound || (a.bound == b.bound && a.depth < b.depth);
  }
};

// LP values at most this far from 0 or 1 count as integral.
constexpr double kIntegral = 1e-6;

// The node's decisions as pricing and the master read them. An arc i -> j on some route leaves
// i no other way out and j no other way in, and both covered.
NodeRestrictions restrictions_of(const TopFormulation& f, const BranchNode& node) {
  const auto nodes = static_cast<std::size_t>(f.end_node() + 1);
  NodeRestrictions restrictions;
  restrictions.allowed.assign(nodes, 1);
  restrictions.covered.assign(nodes, 0);
  if (!node.forbidden_arcs.empty() || !node.required_arcs.empty()) restrictions.arc_allowed.assign(f.arcs.size(), 1);
  for (const int t : node.forbidden) restrictions.allowed[static_cast<std::size_t>(t)] = 0;
  for (const int t : node.covered) restrictions.covered[static_cast<std::size_t>(t)] = 1;
  for (const int a : node.forbidden_arcs) restrictions.arc_allowed[static_cast<std::size_t>(a)] = 0;
  for (const int a : node.required_arcs) {
    const Arc& kept = f.arcs[static_cast<std::size_t>(a)];
    for (const int other : f.arcs_out[static_cast<std::size_t>(kept.tail)]) {
      if (other != a) restrictions.arc_allowed[static_cast<std::size_t>(other)] = 0;
    }
    for (const int other : f.arcs_in[static_cast<std::size_t>(kept.head)]) {
      if (other != a) restrictions.arc_allowed[static_cast<std::size_t>(other)] = 0;
    }
    restrictions.covered[static_cast<std::size_t>(kept.tail)] = 1;
    restrictions.covered[static_cast<std::size_t>(kept.head)] = 1;
  }
  return restrictions;
}

// What to branch on at a node whose LP is optimal: the target covered most fractionally, else
// the arc between targets flown most fractionally. With both integral, elementary routes are
// whole (each target's neighbours on its routes are fixed): `whole` says the LP is a solution.
struct BranchChoice {
  int target = -1;
  int arc = -1;
  bool whole = false;
};

template <class Policy>
BranchChoice choose_branch(const TopFormulation& f, const Master<Policy>& master, const BranchNode& node,
                           const NodeRestrictions& decided, bool elementary) {
  const auto nodes = static_cast<std::size_t>(f.end_node() + 1);
  std::vector<double> cover(nodes, 0.0);
  std::vector<double> flow(f.arcs.size(), 0.0);
  bool whole = master.slack() <= kIntegral && elementary;
  const double* values = master.values();
  for (std::size_t c = 0; c < master.routes().size(); ++c) {
    if (values[c] <= kUsedColumn) continue;
    if (values[c] < 1.0 - kIntegral) whole = false;
    const std::vector<int>& route = master.routes()[c];
    for (std::size_t k = 0; k < route.size(); ++k) {
      cover[static_cast<std::size_t>(route[k])] += values[c];
      if (k + 1 < route.size()) flow[static_cast<std::size_t>(master.arc(route[k], route[k + 1]))] += values[c];
    }
  }
  BranchChoice choice;
  double most_fractional = kIntegral;
  // A target or arc already decided is never branched on again (a slack may leave its cover short).
  for (int t = 1; t <= f.num_targets(); ++t) {
    const auto at = static_cast<std::size_t>(t);
    if (!decided.allowed[at] || decided.covered[at]) continue;
    const double fraction = std::min(cover[at], 1.0 - cover[at]);
    if (fraction > most_fractional) {
      most_fractional = fraction;
      choice.target = t;
    }
  }
  if (choice.target >= 0) return choice;
  for (std::size_t a = 0; a < f.arcs.size(); ++a) {
    const bool fixed = (!decided.arc_allowed.empty() && !decided.arc_allowed[a]) ||
                       std::find(node.required_arcs.begin(), node.required_arcs.end(), static_cast<int>(a)) !=
                           node.required_arcs.end();
    if (fixed) continue;
    const double fraction = std::min(flow[a], 1.0 - flow[a]);
    if (fraction > most_fractional) {
      most_fractional = fraction;
      choice.arc = static_cast<int>(a);
    }
  }
  choice.whole = choice.arc < 0 && whole;
  return choice;
}

}  // namespace

ScoreBranching branch_on_targets(const TopFormulation& f, const ScoreBound& root, Score incumbent,
                                 const BranchingOptions& branching, const RouteBoundOptions& options,
                                 const Deadline& deadline) {
  const auto started = std::chrono::steady_clock::now();
  ScoreBranching result;
  result.incumbent = incumbent;
  result.bound = root.bound;
  const auto threshold = [&] {
    const double next = static_cast<double>(result.incumbent + branching.step);
    return next - branching.relative_margin * std::max(1.0, next);
  };
  if (!std::isfinite(root.bound)) return result;
  if (f.num_targets() == 0 || root.bound < threshold()) {
    result.proven = true;
    return result;
  }
  const ScorePolicy policy;
  double total_score = 0.0;
  for (int t = 1; t <= f.num_targets(); ++t) total_score += static_cast<double>(f.score[static_cast<std::size_t>(t)]);
  Master<ScorePolicy> master(f, policy, total_score + 1.0);
  for (const auto& route : root.master_routes) master.add(route);
  for (const SubsetRow& cut : root.subset_rows) master.add_cut(cut);
  Neighbourhoods ng(f, options.initial_neighbourhood, options.max_neighbourhood);
  for (std::size_t v = 0; v < root.neighbourhoods.size(); ++v) {
    for (const int u : root.neighbourhoods[v]) ng.add(static_cast<int>(v), u);
  }
  const bool shortcuts = shortcuts_hold(f);

  std::vector<BranchNode> open{BranchNode{root.bound, 0, {}, {}, {}, {}}};
  double closed_bound = -kInfinity;  // the best bound of a leaf it closed (pruned, solved or unresolved)
  const auto close = [&](double bound) { closed_bound = std::max(closed_bound, bound); };
  NodeRestrictions restrictions;
  while (!open.empty()) {
    if (deadline.expired() || result.nodes >= branching.node_limit) {
      result.stopped = true;
      break;
    }
    if (branching.on_node) {
      const double tree_bound = std::min(root.bound, std::max(closed_bound, open.front().bound));
      branching.on_node(result.nodes, tree_bound, result.incumbent);
    }
    std::pop_heap(open.begin(), open.end(), LowerBound{});
    BranchNode node = std::move(open.back());
    open.pop_back();
    if (node.bound < threshold()) {
      close(node.bound);
      continue;
    }
    // Undo the last node's rows, then make this node's.
    for (std::size_t t = 1; t < restrictions.allowed.size(); ++t) {
      if (!restrictions.allowed[t] || restrictions.covered[t]) {
        master.restrict_target(static_cast<int>(t), -kInfinity, 1.0);
      }
    }
    restrictions = restrictions_of(f, node);
    for (std::size_t t = 1; t < restrictions.allowed.size(); ++t) {
      if (!restrictions.allowed[t]) master.restrict_target(static_cast<int>(t), -kInfinity, 0.0);
      if (restrictions.covered[t]) master.restrict_target(static_cast<int>(t), 1.0, 1.0);
    }
    master.restrict_routes(&restrictions);
    RouteBoundOptions node_options = options;
    node_options.on_round = nullptr;  // the tree reports per node
    node_options.stop_below = threshold();
    node_options.stop_at_lp = threshold();
    ScoreBound priced;
    priced.bound = node.bound;
    run_column_generation(f, policy, node_options, restrictions, shortcuts, master, ng, deadline, priced);
    ++result.nodes;
    result.labels += priced.labels;
    result.max_depth = std::max(result.max_depth, node.depth);
    node.bound = std::min(node.bound, priced.bound);
    if (node.bound < threshold()) {
      close(node.bound);
      continue;
    }
    if (!priced.converged && !priced.reached_lp) {
      if (deadline.expired()) {
        open.push_back(std::move(node));
        std::push_heap(open.begin(), open.end(), LowerBound{});
        result.stopped = true;
        break;
      }
      // Pricing gave up at its label limit: the node keeps its bound, unbranched.
      ++result.unresolved;
      close(node.bound);
      continue;
    }
    const BranchChoice choice = choose_branch(f, master, node, restrictions, priced.elementary || priced.reached_lp);
    if (choice.target < 0 && choice.arc < 0) {
      if (!choice.whole) {
        // Integral flows over non-elementary routes at full ng-sets: branching ends here.
        close(node.bound);
        ++result.unresolved;
        continue;
      }
      std::vector<std::vector<int>> used;
      Score score = 0;
      const double* values = master.values();
      for (std::size_t c = 0; c < master.routes().size(); ++c) {
        if (values[c] <= kUsedColumn) continue;
        used.push_back(master.routes()[c]);
        for (const int t : used.back()) score += f.score[static_cast<std::size_t>(t)];
      }
      if (score > result.incumbent) {
        result.incumbent = score;
        result.solution = std::move(used);
      }
      if (priced.converged) {
        close(node.bound);  // the node's LP optimum is this solution: nothing in it scores more
      } else {
        // Pricing stopped early at the old step: the node may still hold a better solution, so it
        // goes back, to be priced against the new step.
        open.push_back(std::move(node));
        std::push_heap(open.begin(), open.end(), LowerBound{});
      }
      continue;
    }
    ++(choice.target >= 0 ? result.target_branches : result.arc_branches);
    if (priced.reached_lp) ++result.early_branches;
    for (const bool on_a_route : {false, true}) {
      BranchNode child = node;
      child.depth = node.depth + 1;
      if (choice.target >= 0) {
        (on_a_route ? child.covered : child.forbidden).push_back(choice.target);
      } else {
        (on_a_route ? child.required_arcs : child.forbidden_arcs).push_back(choice.arc);
      }
      open.push_back(std::move(child));
      std::push_heap(open.begin(), open.end(), LowerBound{});
    }
  }
  result.open = static_cast<int>(open.size());
  double open_bound = -kInfinity;
  for (const BranchNode& node : open) open_bound = std::max(open_bound, node.bound);
  result.bound = std::min(root.bound, std::max(closed_bound, open_bound));
  result.proven = open.empty() && result.unresolved == 0;
  result.columns = master.columns();
  result.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return result;
}

nlohmann::json ScoreBranching::to_json() const {
  return {{"incumbent", incumbent},
          {"proven", proven},
          {"bound", std::isfinite(bound) ? nlohmann::json(bound) : nlohmann::json(nullptr)},
          {"nodes", nodes},
          {"open", open},
          {"unresolved", unresolved},
          {"max_depth", max_depth},
          {"target_branches", target_branches},
          {"arc_branches", arc_branches},
          {"early_branches", early_branches},
          {"columns", columns},
          {"labels", labels},
          {"stopped", stopped},
          {"solution_found", !solution.empty()},
          {"time_s", time_s}};
}

RoutePrices ScoreBound::prices(const TopFormulation& f) const {
  return prices_of(f, *this, 1.0, ScorePolicy::kLengthWeight);
}

RoutePrices DistanceBound::prices(const TopFormulation& f) const {
  return prices_of(f, *this, score_dual, DistancePolicy::kLengthWeight);
}

}  // namespace uavcover::mip
