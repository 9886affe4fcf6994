#include "solvers/exact_dp/exact_dp_solver.h"

#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "solvers/reachability.h"

namespace uavcover {
namespace {

// Above this the O(n²) shortest paths alone take minutes; the subset DP itself is far smaller.
constexpr int kExactDpMaxNodes = 20000;
constexpr Distance kInfinity = std::numeric_limits<Distance>::infinity();
using Mask = std::uint32_t;

int lowest_bit(Mask mask) { return __builtin_ctz(mask); }

class ExactDpSolver final : public Solver {
 public:
  explicit ExactDpSolver(ExactDpParams params) : params_(params) {}
  std::string name() const override { return "exact-dp"; }
  nlohmann::json parameters() const override { return params_.to_json(); }
  SolveResult solve(const Instance& instance, SolveContext& context) override;

 private:
  ExactDpParams params_;
};

SolveResult ExactDpSolver::solve(const Instance& instance, SolveContext& context) {
  // The routable targets include the directly reachable ones: too many of those is known in O(n),
  // before the O(n²) shortest paths below.
  if (const auto reachable = instance.reachable_targets().size();
      reachable > static_cast<std::size_t>(params_.max_targets)) {
    throw std::invalid_argument("exact-dp handles at most max_targets=" + std::to_string(params_.max_targets) +
                                " reachable targets; '" + instance.name() + "' has at least " +
                                std::to_string(reachable) + ": use --subsample or a heuristic (nn, mmas-ls)");
  }
  if (instance.num_nodes() > kExactDpMaxNodes) {
    throw std::invalid_argument("exact-dp reads shortest paths over all nodes in O(n²): at most " +
                                std::to_string(kExactDpMaxNodes) + " nodes; '" + instance.name() + "' has " +
                                std::to_string(instance.num_nodes()) + ": use --subsample or a heuristic (nn, mmas-ls)");
  }
  // Targets that could lie on some route within range (shortest paths: any matrix).
  const std::vector<NodeIndex> targets = routable_targets(instance);
  const int n = static_cast<int>(targets.size());
  if (n > params_.max_targets) {
    throw std::invalid_argument("exact-dp handles at most max_targets=" +
                                std::to_string(params_.max_targets) + " reachable targets; '" +
                                instance.name() + "' has " + std::to_string(n));
  }
  const NodeIndex start = Instance::start_depot();
  const NodeIndex end = instance.end_depot();
  const Mask subsets = Mask{1} << n;
  const auto at = [n](Mask set, int last) {
    return static_cast<std::size_t>(set) * static_cast<std::size_t>(n) + static_cast<std::size_t>(last);
  };

  SolveResult result;
  Score reachable_score = 0;
  for (NodeIndex t : targets) reachable_score += instance.score(t);
  result.stats.details["candidate_targets"] = n;

  // Held-Karp over subsets in increasing order: path[set, last] is the shortest path from the
  // start depot through exactly `set`, ending at target `last` (which is in `set`).
  std::vector<Distance> path(static_cast<std::size_t>(subsets) * static_cast<std::size_t>(n), kInfinity);
  std::vector<std::int8_t> previous(path.size(), -1);
  for (int j = 0; j < n; ++j) path[at(Mask{1} << j, j)] = instance.distance(start, targets[static_cast<std::size_t>(j)]);
  std::vector<Distance> route(subsets, kInfinity);
  std::vector<std::int8_t> route_last(subsets, -1);
  route[0] = 0.0;
  bool interrupted = false;
  for (Mask set = 1; set < subsets; ++set) {
    if ((set & 0xfffu) == 0 && context.deadline.expired()) {
      interrupted = true;
      break;
    }
    for (int last = 0; last < n; ++last) {
      if (!(set & (Mask{1} << last))) continue;
      const Mask before = set & ~(Mask{1} << last);
      if (before != 0) {
        Distance best = kInfinity;
        std::int8_t best_previous = -1;
        for (int k = 0; k < n; ++k) {
          if (!(before & (Mask{1} << k))) continue;
          const Distance via = path[at(before, k)] +
                               instance.distance(targets[static_cast<std::size_t>(k)],
                                                 targets[static_cast<std::size_t>(last)]);
          if (via < best) {
            best = via;
            best_previous = static_cast<std::int8_t>(k);
          }
        }
        path[at(set, last)] = best;
        previous[at(set, last)] = best_previous;
      }
      const Distance closed = path[at(set, last)] + instance.distance(targets[static_cast<std::size_t>(last)], end);
      if (closed < route[set]) {
        route[set] = closed;
        route_last[set] = static_cast<std::int8_t>(last);
      }
    }
    if (!fits_range(route[set], instance.flight_range())) route[set] = kInfinity;
  }
  if (interrupted) {
    result.stats.bound = static_cast<double>(reachable_score);
    result.stats.interrupted = true;
    result.stats.time_s = context.deadline.elapsed_s();
    return result;
  }
  long long feasible_sets = 0;
  for (Mask set = 1; set < subsets; ++set) feasible_sets += route[set] < kInfinity ? 1 : 0;
  result.stats.details["feasible_subsets"] = feasible_sets;

  // cover[k][set]: least total length of at most k feasible routes visiting exactly `set`.
  // The route holding set's lowest target is enumerated explicitly (T ∋ lowest), the rest is
  // covered by k - 1 routes: each packing is met once, never as a permutation of its routes.
  const int levels = std::min(instance.uavs(), n);
  std::vector<std::vector<Distance>> cover(1, std::vector<Distance>(subsets, kInfinity));
  std::vector<std::vector<Mask>> choice(1, std::vector<Mask>(subsets, 0));
  cover[0][0] = 0.0;
  int completed = 0;
  for (int k = 1; k <= levels && !interrupted; ++k) {
    std::vector<Distance> level(subsets, kInfinity);
    std::vector<Mask> level_choice(subsets, 0);
    level[0] = 0.0;
    const std::vector<Distance>& fewer = cover[static_cast<std::size_t>(k - 1)];
    for (Mask set = 1; set < subsets; ++set) {
      if ((set & 0xfffu) == 0 && context.deadline.expired()) {
        interrupted = true;
        break;
      }
      const Mask low = Mask{1} << lowest_bit(set);
      const Mask rest = set & ~low;
      // Walk every sub-mask of `rest`, including rest itself and the empty set.
      Mask sub = rest;
      while (true) {
        const Mask first_route = sub | low;
        if (route[first_route] < kInfinity) {
          const Distance others = fewer[set & ~first_route];
          const Distance total = route[first_route] + others;
          if (total < level[set]) {
            level[set] = total;
            level_choice[set] = first_route;
          }
        }
        if (sub == 0) break;
        sub = (sub - 1) & rest;
      }
    }
    if (interrupted) break;
    cover.push_back(std::move(level));
    choice.push_back(std::move(level_choice));
    completed = k;
  }

  // The best covered set: most score, then least distance; ties keep the first set met.
  const std::vector<Distance>& final_cover = cover[static_cast<std::size_t>(completed)];
  Mask best_set = 0;
  Objective best{0, 0.0};
  for (Mask set = 1; set < subsets; ++set) {
    if (final_cover[set] == kInfinity) continue;
    Score score = 0;
    for (int j = 0; j < n; ++j) {
      if (set & (Mask{1} << j)) score += instance.score(targets[static_cast<std::size_t>(j)]);
    }
    const Objective candidate{score, final_cover[set]};
    if (is_better(candidate, best)) {
      best = candidate;
      best_set = set;
    }
  }

  // Unpack: peel off the chosen route at each level, then walk Held-Karp's predecessors.
  Mask remaining = best_set;
  for (int k = completed; k >= 1 && remaining != 0; --k) {
    const Mask chosen = choice[static_cast<std::size_t>(k)][remaining];
    Route one;
    Mask set = chosen;
    int last = route_last[set];
    while (set != 0) {
      one.targets.push_back(targets[static_cast<std::size_t>(last)]);
      const int before = previous[at(set, last)];
      set &= ~(Mask{1} << last);
      last = before;
    }
    one.targets = std::vector<NodeIndex>(one.targets.rbegin(), one.targets.rend());
    result.solution.routes.push_back(std::move(one));
    remaining &= ~chosen;
  }

  result.stats.optimal = !interrupted;
  result.stats.interrupted = interrupted;
  result.stats.bound = static_cast<double>(interrupted ? reachable_score : best.score);
  result.stats.iterations = completed;
  result.stats.details["routes_levels_completed"] = completed;
  result.stats.time_s = context.deadline.elapsed_s();
  return result;
}

}  // namespace

std::unique_ptr<Solver> make_exact_dp_solver(const ExactDpParams& params) {
  params.validate();
  return std::make_unique<ExactDpSolver>(params);
}

}  // namespace uavcover
