#include "solvers/reachability.h"

#include <algorithm>
#include <limits>

namespace uavcover {

std::vector<Distance> shortest_paths_from(const Instance& instance, NodeIndex source, bool reverse,
                                          const Deadline* deadline) {
  constexpr Distance kInfinity = std::numeric_limits<Distance>::infinity();
  const auto nodes = static_cast<std::size_t>(instance.num_nodes());
  std::vector<Distance> best(nodes, kInfinity);
  std::vector<char> done(nodes, 0);
  best[static_cast<std::size_t>(source)] = 0.0;
  for (std::size_t round = 0; round < nodes; ++round) {
    if (deadline != nullptr && round % 64 == 0 && deadline->expired()) return {};
    std::size_t next = nodes;
    for (std::size_t v = 0; v < nodes; ++v) {
      if (!done[v] && (next == nodes || best[v] < best[next])) next = v;
    }
    if (next == nodes || best[next] == kInfinity) break;
    done[next] = 1;
    for (std::size_t v = 0; v < nodes; ++v) {
      const auto a = static_cast<NodeIndex>(reverse ? v : next);
      const auto b = static_cast<NodeIndex>(reverse ? next : v);
      const Distance through = best[next] + instance.distance(a, b);
      if (through < best[v]) best[v] = through;
    }
  }
  return best;
}

bool keeps_triangle_inequality(const Instance& instance) {
  if (instance.explicit_distances()) return false;
  const DistanceRule& rule = instance.distance_rule();
  const bool plane = rule.metric == CoordinateMetric::euclidean || rule.metric == CoordinateMetric::att;
  return plane && (rule.rounding == DistanceRounding::none || rule.rounding == DistanceRounding::ceil);
}

namespace {
// nullopt when `deadline` stopped the shortest paths.
std::optional<std::vector<NodeIndex>> routable_targets_by(const Instance& instance, const Deadline* deadline) {
  std::vector<NodeIndex> direct = instance.reachable_targets();
  // Shortest paths are never longer than the direct legs: when every round trip fits, so does
  // every shortest one; and where no path is shorter than its leg, they are the legs.
  if (static_cast<int>(direct.size()) == instance.num_targets() || keeps_triangle_inequality(instance)) return direct;
  const auto from_start = shortest_paths_from(instance, Instance::start_depot(), false, deadline);
  if (from_start.empty()) return std::nullopt;
  const auto to_end = shortest_paths_from(instance, instance.end_depot(), true, deadline);
  if (to_end.empty()) return std::nullopt;
  std::vector<NodeIndex> routable;
  for (NodeIndex t = instance.first_target(); t <= instance.last_target(); ++t) {
    const auto i = static_cast<std::size_t>(t);
    if (fits_range(from_start[i] + to_end[i], instance.flight_range())) routable.push_back(t);
  }
  return routable;
}

Score score_of(const Instance& instance, const std::vector<NodeIndex>& targets) {
  Score total = 0;
  for (NodeIndex t : targets) total += instance.score(t);
  return total;
}
}  // namespace

std::vector<NodeIndex> routable_targets(const Instance& instance) { return *routable_targets_by(instance, nullptr); }

Score routable_score(const Instance& instance) { return score_of(instance, routable_targets(instance)); }

std::optional<Score> routable_score(const Instance& instance, const Deadline& deadline) {
  const auto targets = routable_targets_by(instance, &deadline);
  if (!targets) return std::nullopt;
  return score_of(instance, *targets);
}

int useful_fleet(const Instance& instance) {
  // Cheap test first: the direct reachable set is a subset of the routable one.
  if (instance.uavs() <= static_cast<int>(instance.reachable_targets().size())) return instance.uavs();
  const int routable = static_cast<int>(routable_targets(instance).size());
  return std::min(instance.uavs(), std::max(1, routable));
}

}  // namespace uavcover
