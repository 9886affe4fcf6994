#include "solvers/mip/route_bound.h"

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <queue>
#include <set>
#include <utility>

#include <CoinPackedMatrix.hpp>
#include <CoinPackedVector.hpp>
#include <OsiClpSolverInterface.hpp>

#include "solvers/mip/completion_bound.h"

namespace uavcover::mip {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
// A route joins the master only when its reduced profit beats this (LP noise is ~1e-9).
constexpr double kImprovingProfit = 1e-7;
// Reduced profits at most this are treated as zero when deciding which targets pricing visits.
constexpr double kZeroProfit = 1e-9;
// A master column used by the LP solution.
constexpr double kUsedColumn = 1e-6;
// Labels between deadline checks.
constexpr long long kLabelsPerCheck = 4096;

using Memory = std::uint32_t;

// The ng-neighbourhood N(v) of every target: v itself first, then near targets. A label at v
// remembers, as bits over N(v), which of those targets it visited since it last left them alone.
class Neighbourhoods {
 public:
  Neighbourhoods(const TopFormulation& f, int initial_size, int max_size)
      : nodes_(f.end_node() + 1),
        max_size_(std::clamp(max_size, 1, 32)),
        members_(static_cast<std::size_t>(nodes_)),
        position_(static_cast<std::size_t>(nodes_ * nodes_), -1) {
    // Nearness by the shorter arc either way; targets with no arc between them never neighbour.
    std::vector<double> gap(static_cast<std::size_t>(nodes_ * nodes_), kInfinity);
    for (const Arc& arc : f.arcs) {
      auto& forward = gap[static_cast<std::size_t>(arc.tail * nodes_ + arc.head)];
      auto& backward = gap[static_cast<std::size_t>(arc.head * nodes_ + arc.tail)];
      forward = std::min(forward, arc.length);
      backward = std::min(backward, arc.length);
    }
    const int size = std::clamp(initial_size, 1, max_size_);
    for (int v = 1; v <= f.num_targets(); ++v) {
      std::vector<int> others;
      for (int u = 1; u <= f.num_targets(); ++u) {
        if (u != v && std::isfinite(gap[static_cast<std::size_t>(v * nodes_ + u)])) others.push_back(u);
      }
      std::stable_sort(others.begin(), others.end(), [&](int a, int b) {
        return gap[static_cast<std::size_t>(v * nodes_ + a)] < gap[static_cast<std::size_t>(v * nodes_ + b)];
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
    position_[static_cast<std::size_t>(v * nodes_ + u)] = static_cast<std::int8_t>(list.size());
    list.push_back(u);
    return true;
  }

  // True when a label at `at` with `memory` may not go on to `target`.
  bool forbids(int at, Memory memory, int target) const {
    const int bit = position(at, target);
    return bit >= 0 && ((memory >> bit) & 1U) != 0;
  }

  // The memory on arriving at `to` from `from`: `to` itself, and what `from` remembered of N(to).
  Memory extend(int from, Memory memory, int to) const {
    Memory next = Memory{1} << position(to, to);
    const auto& list = members_[static_cast<std::size_t>(from)];
    while (memory != 0) {
      const int bit = std::countr_zero(memory);
      memory &= memory - 1;
      const int kept = position(to, list[static_cast<std::size_t>(bit)]);
      if (kept >= 0) next |= Memory{1} << kept;
    }
    return next;
  }

 private:
  int position(int v, int u) const { return position_[static_cast<std::size_t>(v * nodes_ + u)]; }

  int nodes_;
  int max_size_;
  std::vector<std::vector<int>> members_;
  std::vector<std::int8_t> position_;
};

struct Label {
  int node = 0;
  int parent = -1;
  Distance length = 0.0;
  double profit = 0.0;  // reduced profit collected so far
  Memory memory = 0;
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
  std::vector<double> length(static_cast<std::size_t>(nodes * nodes), kInfinity);
  for (const Arc& arc : f.arcs) length[static_cast<std::size_t>(arc.tail * nodes + arc.head)] = arc.length;
  for (int j = 1; j <= f.num_targets(); ++j) {
    for (int in : f.arcs_in[static_cast<std::size_t>(j)]) {
      const Arc& first = f.arcs[static_cast<std::size_t>(in)];
      for (int out : f.arcs_out[static_cast<std::size_t>(j)]) {
        const Arc& second = f.arcs[static_cast<std::size_t>(out)];
        if (first.tail == second.head || (first.tail == 0 && second.head == f.end_node())) continue;
        const double direct = length[static_cast<std::size_t>(first.tail * nodes + second.head)];
        if (!(direct <= first.length + second.length + 1e-9)) return false;
      }
    }
  }
  return true;
}

// The ng-routes of largest reduced profit Σ (p_i - π_i) - μ: a forward labelling over the arcs,
// labels taken shortest first, a label dropped when another at its node is no longer, collects no
// less and remembers a subset of what it remembers.
// With `labels_per_node` > 0 it is a heuristic: a node keeps at most that many labels (those that
// collected most), which finds improving routes fast while the duals are still far off; such a
// round is never complete.
Pricing price(const TopFormulation& f, const Neighbourhoods& ng, const std::vector<double>& profit,
              double mu, bool shortcuts, int labels_per_node, const RouteBoundOptions& options,
              const Deadline& deadline) {
  Pricing result;
  bool truncated = false;
  const int end = f.end_node();
  std::vector<char> candidate(static_cast<std::size_t>(end + 1), 0);
  for (int t = 1; t <= f.num_targets(); ++t) {
    candidate[static_cast<std::size_t>(t)] = !shortcuts || profit[static_cast<std::size_t>(t)] > kZeroProfit;
  }
  const ProspectBound prospect_after(f, profit, candidate);
  const std::vector<Distance> closing = closing_lengths(f);

  std::vector<Label> labels;
  std::vector<char> dead;
  // The undominated labels at each node, with the fields dominance compares stored inline: the
  // scans over them are the hot loop of the whole bound.
  struct Live {
    Distance length;
    double profit;
    Memory memory;
    int index;
  };
  std::vector<std::vector<Live>> live(static_cast<std::size_t>(end + 1));
  using Entry = std::pair<Distance, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
  labels.push_back(Label{});
  dead.push_back(0);
  queue.emplace(0.0, 0);
  std::vector<std::pair<double, int>> improving;  // (reduced profit, label closed by the route)

  while (!queue.empty()) {
    if (static_cast<long long>(labels.size()) > options.label_limit) {
      result.labels = static_cast<long long>(labels.size());
      return result;
    }
    const int index = queue.top().second;
    queue.pop();
    if (dead[static_cast<std::size_t>(index)]) continue;
    const Label label = labels[static_cast<std::size_t>(index)];
    if (label.node != 0) {
      if (label.length + closing[static_cast<std::size_t>(label.node)] <= f.range_limit) {
        const double value = label.profit - mu;
        result.best = std::max(result.best, value);
        if (value > kImprovingProfit) improving.emplace_back(value, index);
      }
    }
    // Nothing beyond this label can beat the best route so far (nor be improving).
    const double prospect = label.profit + prospect_after(label.node, label.length) - mu;
    if (prospect <= std::max(result.best, kImprovingProfit)) continue;
    for (int arc_index : f.arcs_out[static_cast<std::size_t>(label.node)]) {
      const Arc& arc = f.arcs[static_cast<std::size_t>(arc_index)];
      const int head = arc.head;
      if (head == end || !candidate[static_cast<std::size_t>(head)]) continue;
      if (ng.forbids(label.node, label.memory, head)) continue;
      const Distance length = label.length + arc.length;
      if (length + f.to_end[static_cast<std::size_t>(head)] > f.range_limit) continue;
      const double collected = label.profit + profit[static_cast<std::size_t>(head)];
      if (collected + prospect_after(head, length) - mu <= std::max(result.best, kImprovingProfit)) continue;
      const Memory memory = ng.extend(label.node, label.memory, head);
      auto& here = live[static_cast<std::size_t>(head)];
      bool dominated = false;
      for (const Live& o : here) {
        if (o.length <= length && o.profit >= collected && (o.memory & ~memory) == 0) {
          dominated = true;
          break;
        }
      }
      if (dominated) continue;
      for (std::size_t k = 0; k < here.size();) {
        const Live& o = here[k];
        if (length <= o.length && collected >= o.profit && (memory & ~o.memory) == 0) {
          dead[static_cast<std::size_t>(o.index)] = 1;
          here[k] = here.back();
          here.pop_back();
        } else {
          ++k;
        }
      }
      if (labels_per_node > 0 && static_cast<int>(here.size()) >= labels_per_node) {
        truncated = true;
        const auto poorest = std::min_element(here.begin(), here.end(),
                                              [](const Live& a, const Live& b) { return a.profit < b.profit; });
        if (poorest->profit >= collected) continue;
        dead[static_cast<std::size_t>(poorest->index)] = 1;
        *poorest = here.back();
        here.pop_back();
      }
      const int added = static_cast<int>(labels.size());
      labels.push_back(Label{head, index, length, collected, memory});
      dead.push_back(0);
      here.push_back(Live{length, collected, memory, added});
      queue.emplace(length, added);
      if (added % kLabelsPerCheck == 0 && deadline.expired()) {
        result.labels = static_cast<long long>(labels.size());
        return result;
      }
    }
  }
  result.complete = !truncated;
  result.labels = static_cast<long long>(labels.size());
  std::sort(improving.begin(), improving.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  for (std::size_t k = 0; k < improving.size() && static_cast<int>(k) < options.columns_per_round; ++k) {
    std::vector<int> route;
    for (int at = improving[k].second; at > 0; at = labels[static_cast<std::size_t>(at)].parent) {
      route.push_back(labels[static_cast<std::size_t>(at)].node);
    }
    std::reverse(route.begin(), route.end());
    result.routes.push_back(std::move(route));
  }
  return result;
}

bool is_elementary(const std::vector<int>& route) {
  std::vector<int> sorted = route;
  std::sort(sorted.begin(), sorted.end());
  return std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end();
}

// The restricted master: one column per route, rows for the targets (<= 1) and the fleet (<= m).
// Clp minimises, so a column's cost is minus its score.
class Master {
 public:
  explicit Master(const TopFormulation& f) : f_(f), targets_(f.num_targets()) {
    CoinPackedMatrix matrix(true, 0, 0);
    matrix.setDimensions(targets_ + 1, 0);
    std::vector<double> row_upper(static_cast<std::size_t>(targets_), 1.0);
    row_upper.push_back(static_cast<double>(f.uavs));
    const std::vector<double> row_lower(row_upper.size(), -COIN_DBL_MAX);
    lp_.loadProblem(matrix, nullptr, nullptr, nullptr, row_lower.data(), row_upper.data());
    lp_.messageHandler()->setLogLevel(0);
    lp_.setHintParam(OsiDoDualInResolve, false, OsiHintDo);
  }

  // Adds the route unless the master has one with the same targets; true when added.
  bool add(const std::vector<int>& route) {
    std::vector<int> key = route;
    std::sort(key.begin(), key.end());
    if (route.empty() || !keys_.insert(key).second) return false;
    CoinPackedVector column;
    double score = 0.0;
    for (std::size_t k = 0; k < key.size();) {
      std::size_t next = k;
      while (next < key.size() && key[next] == key[k]) ++next;
      column.insert(key[k] - 1, static_cast<double>(next - k));
      score += static_cast<double>(next - k) * static_cast<double>(f_.score[static_cast<std::size_t>(key[k])]);
      k = next;
    }
    column.insert(targets_, 1.0);
    lp_.addCol(column, 0.0, COIN_DBL_MAX, -score);
    routes_.push_back(route);
    return true;
  }

  bool solve() {
    if (solved_once_) {
      lp_.resolve();
    } else {
      lp_.initialSolve();
      solved_once_ = true;
    }
    return lp_.isProvenOptimal();
  }

  double value() const { return -lp_.getObjValue(); }
  // Duals of the target rows (π) and the fleet row (μ), made non-negative.
  double target_dual(int target) const { return std::max(0.0, -lp_.getRowPrice()[target - 1]); }
  double fleet_dual() const { return std::max(0.0, -lp_.getRowPrice()[targets_]); }
  int columns() const { return static_cast<int>(routes_.size()); }
  // Drops every column that visits a target twice: after the ng-sets grew, pricing regenerates
  // those that are still ng-routes.
  void drop_non_elementary() {
    std::vector<int> doomed;
    for (std::size_t c = 0; c < routes_.size(); ++c) {
      if (!is_elementary(routes_[c])) doomed.push_back(static_cast<int>(c));
    }
    if (doomed.empty()) return;
    lp_.deleteCols(static_cast<int>(doomed.size()), doomed.data());
    for (auto it = doomed.rbegin(); it != doomed.rend(); ++it) {
      std::vector<int> key = routes_[static_cast<std::size_t>(*it)];
      std::sort(key.begin(), key.end());
      keys_.erase(key);
      routes_.erase(routes_.begin() + *it);
    }
  }
  // Routes the LP solution uses.
  std::vector<const std::vector<int>*> used_routes() const {
    std::vector<const std::vector<int>*> used;
    const double* values = lp_.getColSolution();
    for (std::size_t c = 0; c < routes_.size(); ++c) {
      if (values[c] > kUsedColumn) used.push_back(&routes_[c]);
    }
    return used;
  }

 private:
  const TopFormulation& f_;
  int targets_;
  OsiClpSolverInterface lp_;
  std::set<std::vector<int>> keys_;
  std::vector<std::vector<int>> routes_;
  bool solved_once_ = false;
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

}  // namespace

nlohmann::json RouteBound::to_json() const {
  return {{"bound", std::isfinite(bound) ? nlohmann::json(bound) : nlohmann::json(nullptr)},
          {"converged", converged},
          {"reached_stop_below", reached_stop_below},
          {"elementary", elementary},
          {"lp_value", lp_value},
          {"rounds", rounds},
          {"heuristic_rounds", heuristic_rounds},
          {"columns", columns},
          {"neighbourhood_growths", neighbourhood_growths},
          {"labels", labels},
          {"stopped", stopped},
          {"time_s", time_s}};
}

RouteBound compute_route_bound(const TopFormulation& f, const std::vector<std::vector<int>>& start_routes,
                               const RouteBoundOptions& options, const Deadline& deadline) {
  const auto started = std::chrono::steady_clock::now();
  RouteBound result;
  const int targets = f.num_targets();
  if (targets == 0) {
    result.bound = 0.0;
    result.converged = result.elementary = true;
    result.target_duals.assign(static_cast<std::size_t>(f.end_node() + 1), 0.0);
    return result;
  }
  Master master(f);
  for (int t = 1; t <= targets; ++t) master.add({t});
  for (const auto& route : start_routes) master.add(route);
  Neighbourhoods ng(f, options.initial_neighbourhood, options.max_neighbourhood);
  const bool shortcuts = shortcuts_hold(f);
  std::vector<double> duals(static_cast<std::size_t>(f.end_node() + 1), 0.0);  // π, 0 at the depots
  std::vector<double> profit = duals;                                           // p − π

  while (!deadline.expired()) {
    if (!master.solve()) {
      result.stopped = true;
      break;
    }
    result.lp_value = master.value();
    double dual_total = 0.0;
    for (int t = 1; t <= targets; ++t) {
      duals[static_cast<std::size_t>(t)] = master.target_dual(t);
      profit[static_cast<std::size_t>(t)] = static_cast<double>(f.score[static_cast<std::size_t>(t)]) - duals[static_cast<std::size_t>(t)];
      dual_total += duals[static_cast<std::size_t>(t)];
    }
    const double mu = master.fleet_dual();
    // A quick heuristic round first; the exact one only when it finds nothing.
    Pricing pricing;
    if (options.heuristic_labels_per_node > 0) {
      pricing = price(f, ng, profit, mu, shortcuts, options.heuristic_labels_per_node, options, deadline);
      ++result.heuristic_rounds;
      result.labels += pricing.labels;
      int added = 0;
      for (const auto& route : pricing.routes) added += master.add(route) ? 1 : 0;
      if (added > 0) continue;
      if (deadline.expired()) break;
    }
    pricing = price(f, ng, profit, mu, shortcuts, 0, options, deadline);
    ++result.rounds;
    result.labels += pricing.labels;
    if (!pricing.complete) {
      result.stopped = true;
      break;
    }
    // The duals, with μ raised by the best reduced profit, are feasible for the dual of the full
    // route LP: their objective bounds every solution's score. Pricing prunes what cannot beat
    // kImprovingProfit, so the best it reports is exact only above that: μ is raised by at least
    // that much.
    const double raised_mu = mu + std::max(kImprovingProfit, pricing.best);
    const double lagrangian = dual_total + static_cast<double>(f.uavs) * raised_mu;
    if (lagrangian < result.bound) {
      result.bound = lagrangian;
      result.target_duals = duals;
      result.fleet_dual = raised_mu;
    }
    if (result.bound < options.stop_below) {
      result.reached_stop_below = true;
      break;
    }
    int added = 0;
    for (const auto& route : pricing.routes) added += master.add(route) ? 1 : 0;
    if (added > 0) continue;
    // No improving route left: the LP is optimal over ng-routes. Make it elementary if it is not.
    const auto used = master.used_routes();
    const bool elementary = std::all_of(used.begin(), used.end(), [](const auto* r) { return is_elementary(*r); });
    if (elementary) {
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
  if (!result.converged && !result.reached_stop_below) result.stopped = true;
  result.columns = master.columns();
  result.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return result;
}

}  // namespace uavcover::mip
