#include "solvers/mip/route_enumeration.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <tuple>
#include <unordered_map>
#include <utility>

// CbcModel.hpp first: the other CBC headers rely on its declarations.
#include <CbcModel.hpp>

#include <CoinPackedVector.hpp>
#include <OsiClpSolverInterface.hpp>

#include "solvers/lp_rows.h"
#include "solvers/mip/completion_bound.h"

namespace uavcover::mip {
namespace {

using TargetSet = std::uint64_t;
constexpr int kMaxTargets = 63;
constexpr long long kLabelsPerCheck = 4096;

struct Partial {
  int node = 0;
  int parent = -1;
  TargetSet visited = 0;
  Distance length = 0.0;
  double profit = 0.0;  // reduced profit Σ (p_i − π_i) so far
};

struct SetAndNode {
  TargetSet visited;
  int node;
  bool operator==(const SetAndNode&) const = default;
};
struct SetAndNodeHash {
  std::size_t operator()(const SetAndNode& key) const {
    return std::hash<TargetSet>{}(key.visited * 0x9E3779B97F4A7C15ULL + static_cast<TargetSet>(key.node));
  }
};

TargetSet bit(int target) { return TargetSet{1} << (target - 1); }

std::vector<int> path_of(const std::vector<Partial>& partials, int last) {
  std::vector<int> route;
  for (int at = last; at >= 0; at = partials[static_cast<std::size_t>(at)].parent) {
    route.push_back(partials[static_cast<std::size_t>(at)].node);
  }
  std::reverse(route.begin(), route.end());
  return route;
}

}  // namespace

nlohmann::json RoutePacking::to_json() const {
  return {{"complete", complete},           {"target", target},
          {"found", found},                 {"best_score", best_score},
          {"total_distance", total_distance}, {"threshold", threshold},
          {"labels", labels},               {"routes_enumerated", routes_enumerated},
          {"nodes", nodes},                 {"stopped_by", stopped_by},
          {"time_s", time_s}};
}

RoutePacking pack_enumerated_routes(const TopFormulation& f, const RouteBound& bound, Score target,
                                    PackingGoal goal, const EnumerationOptions& options,
                                    const Deadline& deadline) {
  const auto started = std::chrono::steady_clock::now();
  RoutePacking result;
  result.target = target;
  const auto finish = [&](const char* reason) {
    result.stopped_by = reason;
    result.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    return result;
  };
  const int targets = f.num_targets();
  const int end = f.end_node();
  if (targets > kMaxTargets || !std::isfinite(bound.bound) || bound.target_duals.size() != static_cast<std::size_t>(end + 1)) {
    return finish("targets");
  }
  // LP noise must never drop a route that belongs to a better solution: the threshold is lowered.
  result.threshold = static_cast<double>(target) - bound.bound - 1e-6 * std::max(1.0, std::abs(bound.bound));
  const double mu = bound.fleet_dual;
  std::vector<double> profit(static_cast<std::size_t>(end + 1), 0.0);
  for (int t = 1; t <= targets; ++t) {
    profit[static_cast<std::size_t>(t)] = static_cast<double>(f.score[static_cast<std::size_t>(t)]) - bound.target_duals[static_cast<std::size_t>(t)];
  }
  const ProspectBound prospect_after(f, profit, std::vector<char>(static_cast<std::size_t>(end + 1), 1));
  const std::vector<Distance> closing = closing_lengths(f);
  const auto hopeless = [&](double collected, int node, Distance length) {
    return collected + prospect_after(node, length) - mu < result.threshold;
  };

  // Level by level (a level = paths through the same number of targets): within a level only the
  // shortest path per (target set, last target) is kept, since the reduced profit depends on the
  // set alone. The start label is index 0.
  std::vector<Partial> partials{Partial{}};
  std::vector<int> level{0};
  std::unordered_map<TargetSet, std::pair<Distance, int>> shortest_route;  // set -> (length, last partial)
  while (!level.empty()) {
    std::unordered_map<SetAndNode, int, SetAndNodeHash> next_level;
    for (const int index : level) {
      const Partial here = partials[static_cast<std::size_t>(index)];
      if (here.node != 0 && here.length + closing[static_cast<std::size_t>(here.node)] <= f.range_limit &&
          here.profit - mu >= result.threshold) {
        const Distance length = here.length + closing[static_cast<std::size_t>(here.node)];
        auto [it, inserted] = shortest_route.try_emplace(here.visited, length, index);
        if (!inserted && length < it->second.first) it->second = {length, index};
        if (static_cast<long long>(shortest_route.size()) > options.route_limit) return finish("routes");
      }
      for (const int arc_index : f.arcs_out[static_cast<std::size_t>(here.node)]) {
        const Arc& arc = f.arcs[static_cast<std::size_t>(arc_index)];
        if (arc.head == end || (here.visited & bit(arc.head)) != 0) continue;
        const Distance length = here.length + arc.length;
        if (length + f.to_end[static_cast<std::size_t>(arc.head)] > f.range_limit) continue;
        const double collected = here.profit + profit[static_cast<std::size_t>(arc.head)];
        if (hopeless(collected, arc.head, length)) continue;
        const Partial next{arc.head, index, here.visited | bit(arc.head), length, collected};
        auto [it, inserted] = next_level.try_emplace(SetAndNode{next.visited, next.node}, static_cast<int>(partials.size()));
        if (inserted) {
          partials.push_back(next);
          if (static_cast<long long>(partials.size()) > options.label_limit) return finish("labels");
          if (static_cast<long long>(partials.size()) % kLabelsPerCheck == 0 && deadline.expired()) return finish("time");
        } else if (length < partials[static_cast<std::size_t>(it->second)].length) {
          partials[static_cast<std::size_t>(it->second)] = next;
        }
      }
    }
    level.clear();
    for (const auto& entry : next_level) level.push_back(entry.second);
    std::sort(level.begin(), level.end());  // a fixed order: the map's is not
  }
  result.labels = static_cast<long long>(partials.size());
  result.routes_enumerated = static_cast<long long>(shortest_route.size());

  // The set packing over the enumerated routes. Clp minimises: the cost is −score, or the length
  // with one more row, score >= target − 0.5 (scores are integers).
  std::vector<std::tuple<TargetSet, int, Distance>> columns;
  for (const auto& [visited, entry] : shortest_route) columns.emplace_back(visited, entry.second, entry.first);
  std::sort(columns.begin(), columns.end());
  if (columns.empty()) {
    result.complete = true;
    result.found = target <= 0;
    return finish("");
  }
  const bool by_distance = goal == PackingGoal::least_distance;
  std::vector<CoinPackedVector> target_rows(static_cast<std::size_t>(targets));
  CoinPackedVector fleet_row;
  CoinPackedVector score_row;
  std::vector<double> cost;
  for (std::size_t c = 0; c < columns.size(); ++c) {
    const auto& [visited, last, length] = columns[c];
    double score = 0.0;
    for (int t = 1; t <= targets; ++t) {
      if ((visited & bit(t)) == 0) continue;
      target_rows[static_cast<std::size_t>(t - 1)].insert(static_cast<int>(c), 1.0);
      score += static_cast<double>(f.score[static_cast<std::size_t>(t)]);
    }
    fleet_row.insert(static_cast<int>(c), 1.0);
    score_row.insert(static_cast<int>(c), score);
    cost.push_back(by_distance ? length : -score);
  }
  LpRows rows;
  for (const CoinPackedVector& row : target_rows) rows.add(row, -COIN_DBL_MAX, 1.0);
  rows.add(fleet_row, -COIN_DBL_MAX, static_cast<double>(f.uavs));
  if (by_distance) rows.add(score_row, static_cast<double>(target) - 0.5, COIN_DBL_MAX);
  const std::vector<double> column_lower(columns.size(), 0.0);
  const std::vector<double> column_upper(columns.size(), 1.0);
  OsiClpSolverInterface lp;
  rows.load_into(lp, static_cast<int>(columns.size()), column_lower.data(), column_upper.data(), cost.data());
  for (int c = 0; c < static_cast<int>(columns.size()); ++c) lp.setInteger(c);
  lp.messageHandler()->setLogLevel(0);
  CbcModel model(lp);
  model.setLogLevel(0);
  model.messageHandler()->setLogLevel(0);
  model.solver()->messageHandler()->setLogLevel(0);
  model.setNumberThreads(0);
  model.setUseElapsedTime(true);
  // Distances are promised to 1e-6; CBC's default cutoff increment (1e-5) is coarser.
  if (by_distance) model.setCutoffIncrement(1e-7);
  const double remaining = deadline.remaining_s();
  if (std::isfinite(remaining)) model.setMaximumSeconds(std::max(0.0, remaining));
  model.branchAndBound();
  result.nodes = model.getNodeCount();
  if (model.isProvenInfeasible()) {
    result.complete = true;  // no packing reaches the target
    return finish("");
  }
  if (!model.isProvenOptimal() || model.isSecondsLimitReached()) return finish("time");
  result.complete = true;
  const double* values = model.bestSolution();
  if (values != nullptr) {
    for (std::size_t c = 0; c < columns.size(); ++c) {
      if (values[c] <= 0.5) continue;
      result.routes.push_back(path_of(partials, std::get<1>(columns[c])));
      result.routes.back().erase(result.routes.back().begin());  // the start depot
      result.total_distance += std::get<2>(columns[c]);
      for (int t : result.routes.back()) result.best_score += f.score[static_cast<std::size_t>(t)];
    }
  }
  result.found = values != nullptr && result.best_score >= target;
  return finish("");
}

}  // namespace uavcover::mip
