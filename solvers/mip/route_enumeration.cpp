#include "solvers/mip/route_enumeration.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <utility>

#include "solvers/mip/completion_bound.h"
#include "solvers/routes/route_model.h"

namespace uavcover::mip {
namespace {

constexpr long long kLabelsPerCheck = 4096;

// A set of local targets, bit (t − 1) mod 64 of word (t − 1) / 64 for target t. The width is a
// template parameter so that each instance pays only for the words it needs (one up to 64
// targets) and every set operation stays a few word operations in the labelling's inner loop.
template <int Words>
struct TargetSet {
  std::array<std::uint64_t, Words> words{};

  static TargetSet of(int target) {
    TargetSet set;
    set.words[static_cast<std::size_t>((target - 1) / 64)] = std::uint64_t{1} << ((target - 1) % 64);
    return set;
  }
  bool has(int target) const {
    return ((words[static_cast<std::size_t>((target - 1) / 64)] >> ((target - 1) % 64)) & 1U) != 0;
  }
  bool meets(const TargetSet& other) const {
    for (std::size_t k = 0; k < words.size(); ++k) {
      if ((words[k] & other.words[k]) != 0) return true;
    }
    return false;
  }
  TargetSet operator|(const TargetSet& other) const {
    TargetSet set;
    for (std::size_t k = 0; k < words.size(); ++k) set.words[k] = words[k] | other.words[k];
    return set;
  }
  bool operator==(const TargetSet&) const = default;
  std::size_t hash() const {
    std::uint64_t h = 0;
    for (const std::uint64_t word : words) h = (h ^ word) * 0x9E3779B97F4A7C15ULL;
    return static_cast<std::size_t>(h ^ (h >> 29));
  }
};

template <int Words>
struct TargetSetHash {
  std::size_t operator()(const TargetSet<Words>& set) const { return set.hash(); }
};

// A path grown from one depot: from the start (`node` is its last target) or back from the end
// (`node` is its first target); `parent` is the path it grew from, towards its depot.
template <int Words>
struct HalfPath {
  int node = 0;
  int parent = -1;
  TargetSet<Words> visited;
  Distance length = 0.0;
  double profit = 0.0;  // reduced profit Σ (p_i − π_i) of its targets
};

template <int Words>
struct SetAndNode {
  TargetSet<Words> visited;
  int node;
  bool operator==(const SetAndNode&) const = default;
};
template <int Words>
struct SetAndNodeHash {
  std::size_t operator()(const SetAndNode<Words>& key) const {
    return key.visited.hash() * 0x9E3779B97F4A7C15ULL + static_cast<std::size_t>(key.node);
  }
};

// Every elementary path from one depot at most `half` long that can still be completed into a
// route of reduced profit >= threshold (by the prospect bound), the shortest per (target set,
// end target); index 0 is the depot itself. Grown level by level (a level = paths through the
// same number of targets), as the reduced profit depends on the set alone.
template <int Words>
struct HalfPaths {
  std::vector<HalfPath<Words>> paths;
  const char* stopped_by = "";  // "", "labels" or "time"
};

template <int Words>
HalfPaths<Words> grow_half_paths(const TopFormulation& f, PathSide side, const RoutePrices& prices, double threshold,
                                 Distance half, long long label_limit, const Deadline& deadline) {
  const std::vector<double>& profit = prices.profit;
  const PathDirection direction(f, side);
  const auto& to_other_depot = direction.to_other_depot;
  // Only elementary paths are listed, so the walks of the prospect bound may skip 2-cycles.
  const ProspectBound prospect(f, profit, std::vector<char>(static_cast<std::size_t>(f.end_node() + 1), 1), side,
                               &deadline, /*two_cycle_free=*/true);
  HalfPaths<Words> result;
  std::vector<HalfPath<Words>>& paths = result.paths;
  paths.push_back(HalfPath<Words>{direction.depot, -1, {}, 0.0, 0.0});
  std::vector<int> level{0};
  while (!level.empty()) {
    std::unordered_map<SetAndNode<Words>, int, SetAndNodeHash<Words>> next_level;
    for (const int index : level) {
      const HalfPath<Words> here = paths[static_cast<std::size_t>(index)];
      for (const int arc_index : direction.arcs_on[static_cast<std::size_t>(here.node)]) {
        const Arc& arc = f.arcs[static_cast<std::size_t>(arc_index)];
        const int next = direction.next(arc);
        if (next == direction.other_depot || here.visited.has(next)) continue;
        const Distance length = here.length + arc.length;
        if (length > half || length + to_other_depot[static_cast<std::size_t>(next)] > f.range_limit) continue;
        const double collected = here.profit + profit[static_cast<std::size_t>(next)];
        const Distance at_least = length + to_other_depot[static_cast<std::size_t>(next)];
        const double best_route = collected + prospect(next, length, here.node) - prices.length_weight * at_least;
        if (best_route - prices.fleet < threshold) continue;
        const HalfPath<Words> grown{next, index, here.visited | TargetSet<Words>::of(next), length, collected};
        auto [it, inserted] =
            next_level.try_emplace(SetAndNode<Words>{grown.visited, next}, static_cast<int>(paths.size()));
        if (inserted) {
          paths.push_back(grown);
          if (static_cast<long long>(paths.size()) > label_limit) {
            result.stopped_by = "labels";
            return result;
          }
          if (static_cast<long long>(paths.size()) % kLabelsPerCheck == 0 && deadline.expired()) {
            result.stopped_by = "time";
            return result;
          }
        } else if (length < paths[static_cast<std::size_t>(it->second)].length) {
          paths[static_cast<std::size_t>(it->second)] = grown;
        }
      }
    }
    level.clear();
    for (const auto& entry : next_level) level.push_back(entry.second);
    std::sort(level.begin(), level.end());  // a fixed order: the map's is not
  }
  return result;
}

// The shortest route found per target set: a path from the start, then (unless -1) one from the
// end, joined by an arc.
struct Joined {
  Distance length;
  int from_start;
  int to_end;
};

// enumerate_routes for instances of at most 64·Words targets.
template <int Words>
RouteEnumeration enumerate_with(const TopFormulation& f, const RoutePrices& prices, double threshold,
                                const EnumerationOptions& options, const Deadline& deadline) {
  RouteEnumeration result;
  const int end = f.end_node();
  const double mu = prices.fleet;
  const double weight = prices.length_weight;
  const auto stop = [&](const char* reason) {
    result.stopped_by = reason;
    result.routes.clear();
    return result;
  };

  // Bidirectional: every route splits where half its range is flown, into a path from the start
  // at most half the range long, the arc across the middle, and a path to the end at most half
  // long (routes that end before the middle close straight from a start path). Growing halves
  // only keeps the number of partial paths near the square root of growing whole routes.
  const Distance half = 0.5 * f.range_limit;
  const HalfPaths<Words> starts =
      grow_half_paths<Words>(f, PathSide::from_start, prices, threshold, half, options.label_limit, deadline);
  result.labels = static_cast<long long>(starts.paths.size());
  if (*starts.stopped_by != '\0') return stop(starts.stopped_by);
  const HalfPaths<Words> ends = grow_half_paths<Words>(f, PathSide::to_end, prices, threshold, half,
                                                       options.label_limit - result.labels, deadline);
  result.labels += static_cast<long long>(ends.paths.size());
  if (*ends.stopped_by != '\0') return stop(ends.stopped_by);
  // Per first target, the paths to the end by decreasing net profit (reduced profit less the
  // weighted length): a join scans them only while the sum can still reach the threshold.
  std::vector<std::vector<int>> ends_at(static_cast<std::size_t>(end + 1));
  for (std::size_t k = 1; k < ends.paths.size(); ++k) ends_at[static_cast<std::size_t>(ends.paths[k].node)].push_back(static_cast<int>(k));
  for (auto& list : ends_at) {
    const auto net = [&](int k) { return ends.paths[static_cast<std::size_t>(k)].profit - weight * ends.paths[static_cast<std::size_t>(k)].length; };
    std::stable_sort(list.begin(), list.end(), [&](int a, int b) { return net(a) > net(b); });
  }
  std::unordered_map<TargetSet<Words>, Joined, TargetSetHash<Words>> shortest_route;
  const auto keep = [&](const TargetSet<Words>& visited, Joined joined) {
    auto [it, inserted] = shortest_route.try_emplace(visited, joined);
    if (!inserted && joined.length < it->second.length) it->second = joined;
    return static_cast<long long>(shortest_route.size()) <= options.route_limit;
  };
  long long joins = 0;
  for (std::size_t s_index = 0; s_index < starts.paths.size(); ++s_index) {
    const HalfPath<Words>& head = starts.paths[s_index];
    for (const int arc_index : f.arcs_out[static_cast<std::size_t>(head.node)]) {
      const Arc& arc = f.arcs[static_cast<std::size_t>(arc_index)];
      const Distance length = head.length + arc.length;
      if (arc.head == end) {
        if (s_index > 0 && length <= f.range_limit && head.profit - weight * length - mu >= threshold &&
            !keep(head.visited, Joined{length, static_cast<int>(s_index), -1})) {
          return stop("routes");
        }
        continue;
      }
      // Within the first half, the start path grown by this arc is a start path of its own.
      if (head.visited.has(arc.head) || length <= half) continue;
      const double needed = threshold + mu + weight * length - head.profit;
      for (const int e_index : ends_at[static_cast<std::size_t>(arc.head)]) {
        const HalfPath<Words>& tail = ends.paths[static_cast<std::size_t>(e_index)];
        if (tail.profit - weight * tail.length < needed) break;
        if (++joins % kLabelsPerCheck == 0 && deadline.expired()) return stop("time");
        if (tail.visited.meets(head.visited) || length + tail.length > f.range_limit) continue;
        if (!keep(head.visited | tail.visited, Joined{length + tail.length, static_cast<int>(s_index), e_index})) {
          return stop("routes");
        }
      }
    }
  }
  result.routes.reserve(shortest_route.size());
  for (const auto& [visited, joined] : shortest_route) {
    result.routes.push_back(EnumeratedRoute{{visited.words.begin(), visited.words.end()}, joined.length,
                                            joined_route(starts.paths, joined.from_start, ends.paths, joined.to_end)});
  }
  std::sort(result.routes.begin(), result.routes.end(), [](const auto& a, const auto& b) { return a.targets < b.targets; });
  result.complete = true;
  return result;
}

}  // namespace

nlohmann::json RoutePacking::to_json() const {
  return {{"complete", complete},           {"target", target},
          {"found", found},                 {"best_score", best_score},
          {"total_distance", total_distance}, {"threshold", threshold},
          {"labels", labels},               {"routes_enumerated", routes_enumerated},
          {"nodes", nodes},                 {"stopped_by", stopped_by},
          {"score_bound", std::isfinite(score_bound) ? nlohmann::json(score_bound) : nlohmann::json(nullptr)},
          {"time_s", time_s}};
}

RouteEnumeration enumerate_routes(const TopFormulation& f, const RoutePrices& prices, double threshold,
                                  const EnumerationOptions& options, const Deadline& deadline) {
  const int targets = f.num_targets();
  if (prices.profit.size() == static_cast<std::size_t>(f.end_node() + 1)) {
    if (targets <= 64) return enumerate_with<1>(f, prices, threshold, options, deadline);
    if (targets <= 128) return enumerate_with<2>(f, prices, threshold, options, deadline);
    if (targets <= 192) return enumerate_with<3>(f, prices, threshold, options, deadline);
    if (targets <= kMaxEnumerationTargets) return enumerate_with<4>(f, prices, threshold, options, deadline);
  }
  RouteEnumeration none;
  none.stopped_by = "targets";
  return none;
}

double score_threshold(const ScoreBound& score_bound, Score target) {
  // The dual point's own bound: with subset-row cuts, `bound` holds their duals, the point does not.
  const double bound = score_bound.dual_point_bound;
  return static_cast<double>(target) - bound - 1e-6 * std::max(1.0, std::abs(bound));
}

double distance_threshold(const DistanceBound& distance_bound, Distance distance_limit) {
  return -(distance_limit - distance_bound.bound) - 1e-6 * std::max(1.0, std::abs(distance_limit));
}

RoutePacking pack_enumerated_routes(const TopFormulation& f, const ScoreBound& bound, Score target,
                                    PackingGoal goal, const EnumerationOptions& options,
                                    const Deadline& deadline) {
  if (!std::isfinite(bound.bound) || !std::isfinite(bound.dual_point_bound)) {
    RoutePacking none;
    none.target = target;
    none.stopped_by = "targets";
    return none;
  }
  return pack_enumerated_routes(f, bound.prices(f), score_threshold(bound, target), target, goal, options, deadline);
}

RoutePacking pack_enumerated_routes(const TopFormulation& f, const RoutePrices& prices, double threshold,
                                    Score target, PackingGoal goal, const EnumerationOptions& options,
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
  result.threshold = threshold;
  const RouteEnumeration enumeration = enumerate_routes(f, prices, threshold, options, deadline);
  result.labels = enumeration.labels;
  if (!enumeration.complete) return finish(enumeration.stopped_by);
  result.routes_enumerated = static_cast<long long>(enumeration.routes.size());
  const std::vector<EnumeratedRoute>& columns = enumeration.routes;

  // The set packing over the enumerated routes: the most score, or the least length with the
  // score row at target − 0.5 (scores are integers).
  if (columns.empty()) {
    result.complete = true;
    result.found = target <= 0;
    return finish("");
  }
  const bool by_distance = goal == PackingGoal::least_distance;
  RouteModel::Shape shape;
  shape.targets = targets;
  shape.fleet = f.uavs;
  shape.score_weight = by_distance ? 0.0 : 1.0;
  shape.length_weight = by_distance ? 1.0 : 0.0;
  if (by_distance) shape.min_score = static_cast<double>(target) - 0.5;
  RouteModel model(shape);
  for (const EnumeratedRoute& column : columns) {
    // The route's own targets, in increasing order (its target set), as coverage rows.
    std::vector<int> rows;
    double score = 0.0;
    for (const int t : column.route) {
      rows.push_back(t - 1);
      score += static_cast<double>(f.score[static_cast<std::size_t>(t)]);
    }
    std::sort(rows.begin(), rows.end());
    model.add_route(std::move(rows), score, column.length);
  }
  RouteModel::PackOptions pack_options;
  if (by_distance) {
    pack_options.cbc.cutoff_increment = kDistanceCutoffIncrement;
    // Nothing longer than the known packing is wanted: a cutoff just above it prunes the tree
    // without ever cutting off that packing itself (its routes are above the threshold).
    if (std::isfinite(options.known_distance)) {
      pack_options.cbc.cutoff = options.known_distance + 1e-6 * std::max(1.0, options.known_distance);
    }
  } else {
    // Only packings reaching the target are wanted (scores are integers): CBC prunes every node
    // whose LP cannot reach it, instead of first proving the best packing below it.
    pack_options.cbc.cutoff = -(static_cast<double>(target) - 0.5);
    // A root solved first (under the deadline) makes CBC's bound usable when the search stops,
    // and a search that ends a little early usually ends between LPs.
    pack_options.root_first = true;
    pack_options.cbc.wind_down_s = std::min(1.0, 0.02 * deadline.remaining_s());
  }
  if (options.packing_nodes >= 0) {
    const long long most = std::numeric_limits<int>::max();
    pack_options.cbc.max_nodes = static_cast<int>(std::min(options.packing_nodes, most));
  }
  const RouteModel::Packing packing = model.pack(pack_options, deadline);
  result.nodes = packing.nodes;
  switch (packing.status) {
    case RouteModel::PackStatus::cut_short:
    case RouteModel::PackStatus::unproven:
      if (!by_distance && std::isfinite(packing.cost_bound)) result.score_bound = -packing.cost_bound;
      return finish(options.packing_nodes >= 0 && packing.nodes >= options.packing_nodes ? "nodes" : "time");
    case RouteModel::PackStatus::infeasible:
      result.complete = true;  // no packing reaches the target
      return finish("");
    case RouteModel::PackStatus::optimal:
      break;
  }
  result.complete = true;
  for (const int c : packing.chosen) {
    const EnumeratedRoute& chosen = columns[static_cast<std::size_t>(c)];
    result.routes.push_back(chosen.route);
    result.total_distance += chosen.length;
    for (int t : result.routes.back()) result.best_score += f.score[static_cast<std::size_t>(t)];
  }
  result.found = packing.has_solution && result.best_score >= target;
  return finish("");
}

}  // namespace uavcover::mip
