#include "solvers/mip/top_formulation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace uavcover::mip {
namespace {

constexpr Distance kInfinity = std::numeric_limits<Distance>::infinity();

// All-pairs shortest path lengths (Floyd-Warshall). They equal the distances for Euclidean
// instances; for other matrices they keep every depot bound a true lower bound. Empty when the
// deadline came first (a partial pass gives upper bounds on path lengths, not lower ones).
std::optional<DistanceMatrix> shortest_paths(const Instance& instance, const Deadline& deadline) {
  // Filled row by row, not by Instance::dense_distances(), so that the deadline can stop it: on
  // 10 000 nodes the 10^8 distances alone take seconds.
  const auto nodes = static_cast<Eigen::Index>(instance.num_nodes());
  DistanceMatrix paths(nodes, nodes);
  for (Eigen::Index from = 0; from < nodes; ++from) {
    if (deadline.expired()) return std::nullopt;
    for (Eigen::Index to = 0; to < nodes; ++to) {
      paths(from, to) = instance.distance(static_cast<NodeIndex>(from), static_cast<NodeIndex>(to));
    }
  }
  for (Eigen::Index via = 0; via < nodes; ++via) {
    if (deadline.expired()) return std::nullopt;
    for (Eigen::Index from = 0; from < nodes; ++from) {
      const Distance first = paths(from, via);
      for (Eigen::Index to = 0; to < nodes; ++to) {
        paths(from, to) = std::min(paths(from, to), first + paths(via, to));
      }
    }
  }
  return paths;
}

// Per instance node, its local number (-1: not in the formulation; the depots are left out).
std::vector<int> local_numbers(const TopFormulation& formulation, const Instance& instance) {
  std::vector<int> local_of(static_cast<std::size_t>(instance.num_nodes()), -1);
  for (int local = 1; local <= formulation.num_targets(); ++local) {
    local_of[static_cast<std::size_t>(formulation.node_of[static_cast<std::size_t>(local)])] = local;
  }
  return local_of;
}

}  // namespace

Distance TopFormulation::flow_lower(int arc) const {
  const Arc& a = arcs[static_cast<std::size_t>(arc)];
  return from_start[static_cast<std::size_t>(a.tail)] + a.length;
}

Distance TopFormulation::flow_upper(int arc) const {
  const Arc& a = arcs[static_cast<std::size_t>(arc)];
  return range_limit - to_end[static_cast<std::size_t>(a.head)];
}

TopFormulation build_formulation(const Instance& instance, const Deadline& deadline) {
  TopFormulation model;
  model.uavs = instance.uavs();
  const Distance range = instance.flight_range();
  model.range_limit = range + kRangeRelativeTolerance * range + kRangeAbsoluteTolerance;
  // Arcs are kept with a little more slack than the range check, so that float noise in the sums
  // below never drops an arc a feasible route uses; the flow bounds enforce the exact limit.
  const Distance arc_slack = 1e-7 * std::max(1.0, range);

  const std::optional<DistanceMatrix> all_paths = shortest_paths(instance, deadline);
  if (!all_paths) {
    model.cut_short = true;
    return model;
  }
  const DistanceMatrix& paths = *all_paths;
  const NodeIndex start = Instance::start_depot();
  const NodeIndex end = instance.end_depot();

  model.node_of.push_back(start);
  for (NodeIndex t = instance.first_target(); t <= instance.last_target(); ++t) {
    if (paths(start, t) + paths(t, end) <= model.range_limit + arc_slack) model.node_of.push_back(t);
  }
  model.node_of.push_back(end);
  const auto nodes = model.node_of.size();
  const int last_target = model.num_targets();
  const int end_local = model.end_node();

  for (std::size_t i = 0; i < nodes; ++i) {
    const NodeIndex node = model.node_of[i];
    model.score.push_back(model.is_target(static_cast<int>(i)) ? instance.score(node) : 0);
    model.from_start.push_back(paths(start, node));
    model.to_end.push_back(paths(node, end));
  }
  model.arcs_out.assign(nodes, {});
  model.arcs_in.assign(nodes, {});
  const auto add_arc = [&](int tail, int head) {
    const Distance length = instance.distance(model.node_of[static_cast<std::size_t>(tail)],
                                              model.node_of[static_cast<std::size_t>(head)]);
    model.arcs_out[static_cast<std::size_t>(tail)].push_back(static_cast<int>(model.arcs.size()));
    model.arcs_in[static_cast<std::size_t>(head)].push_back(static_cast<int>(model.arcs.size()));
    model.arcs.push_back({tail, head, length});
  };
  // Targets standing at one place (identical rows and columns, zero apart) are interchangeable in
  // any route, so a route never needs to visit them in decreasing local order: dropping those arcs
  // loses nothing and leaves no zero-length cycle among them.
  const auto twins = [&](NodeIndex a, NodeIndex b) {
    if (instance.distance(a, b) != 0.0 || instance.distance(b, a) != 0.0) return false;
    for (NodeIndex k = 0; k < instance.num_nodes(); ++k) {
      if (instance.distance(a, k) != instance.distance(b, k) || instance.distance(k, a) != instance.distance(k, b)) {
        return false;
      }
    }
    return true;
  };
  for (int t = 1; t <= last_target; ++t) add_arc(0, t);
  for (int t = 1; t <= last_target; ++t) {
    if (deadline.expired()) {
      model.cut_short = true;
      return model;
    }
    for (int u = 1; u <= last_target; ++u) {
      if (t == u) continue;
      if (u < t && twins(model.node_of[static_cast<std::size_t>(t)], model.node_of[static_cast<std::size_t>(u)])) continue;
      const NodeIndex a = model.node_of[static_cast<std::size_t>(t)];
      const NodeIndex b = model.node_of[static_cast<std::size_t>(u)];
      if (paths(start, a) + instance.distance(a, b) + paths(b, end) <= model.range_limit + arc_slack) {
        add_arc(t, u);
      }
    }
    add_arc(t, end_local);
  }

  // Columns: x, y, then f on every arc that does not leave the start depot.
  int column = static_cast<int>(model.arcs.size()) + last_target;
  model.flow_column.assign(model.arcs.size(), -1);
  for (std::size_t a = 0; a < model.arcs.size(); ++a) {
    if (model.arcs[a].tail != 0) model.flow_column[a] = column++;
  }
  model.columns = column;

  // Two targets conflict when neither order fits in one route, even with shortest paths between.
  model.incompatible.assign(nodes, std::vector<char>(nodes, 0));
  for (int t = 1; t <= last_target; ++t) {
    for (int u = t + 1; u <= last_target; ++u) {
      const NodeIndex a = model.node_of[static_cast<std::size_t>(t)];
      const NodeIndex b = model.node_of[static_cast<std::size_t>(u)];
      const bool a_first = paths(start, a) + paths(a, b) + paths(b, end) <= model.range_limit + arc_slack;
      const bool b_first = paths(start, b) + paths(b, a) + paths(a, end) <= model.range_limit + arc_slack;
      if (!a_first && !b_first) {
        model.incompatible[static_cast<std::size_t>(t)][static_cast<std::size_t>(u)] = 1;
        model.incompatible[static_cast<std::size_t>(u)][static_cast<std::size_t>(t)] = 1;
      }
    }
  }
  return model;
}

bool encode_solution(const TopFormulation& formulation, const Instance& instance,
                     const Solution& solution, std::vector<double>& values) {
  values.assign(static_cast<std::size_t>(formulation.num_columns()), 0.0);
  const std::vector<int> local_of = local_numbers(formulation, instance);
  const auto find_arc = [&](int tail, int head) {
    for (int arc : formulation.arcs_out[static_cast<std::size_t>(tail)]) {
      if (formulation.arcs[static_cast<std::size_t>(arc)].head == head) return arc;
    }
    return -1;
  };
  int routes = 0;
  for (const Route& route : solution.routes) {
    if (route.targets.empty()) continue;
    if (++routes > formulation.uavs) return false;
    if (!fits_range(route_length(instance, route), instance.flight_range())) return false;
    int previous = 0;
    Distance flown = 0.0;
    std::vector<int> path;
    for (NodeIndex node : route.targets) {
      if (!instance.is_target(node)) return false;
      const int local = local_of[static_cast<std::size_t>(node)];
      if (local < 0) return false;
      path.push_back(local);
    }
    path.push_back(formulation.end_node());
    for (int local : path) {
      const int arc = find_arc(previous, local);
      if (arc < 0) return false;
      auto& x = values[static_cast<std::size_t>(formulation.x_column(arc))];
      if (x != 0.0) return false;
      x = 1.0;
      flown += formulation.arcs[static_cast<std::size_t>(arc)].length;
      if (formulation.f_column(arc) >= 0) values[static_cast<std::size_t>(formulation.f_column(arc))] = flown;
      if (formulation.is_target(local)) {
        auto& y = values[static_cast<std::size_t>(formulation.y_column(local))];
        if (y != 0.0) return false;
        y = 1.0;
      }
      previous = local;
    }
  }
  return true;
}

std::vector<std::vector<int>> local_routes(const TopFormulation& formulation, const Instance& instance,
                                           const Solution& solution) {
  const std::vector<int> local_of = local_numbers(formulation, instance);
  std::vector<std::vector<int>> routes;
  for (const Route& route : solution.routes) {
    std::vector<int> local;
    for (NodeIndex node : route.targets) {
      if (instance.is_target(node) && local_of[static_cast<std::size_t>(node)] > 0) {
        local.push_back(local_of[static_cast<std::size_t>(node)]);
      }
    }
    if (!local.empty()) routes.push_back(std::move(local));
  }
  return routes;
}

Solution global_routes(const TopFormulation& formulation, const std::vector<std::vector<int>>& routes) {
  Solution solution;
  for (const auto& local : routes) {
    Route route;
    for (int t : local) route.targets.push_back(formulation.node_of[static_cast<std::size_t>(t)]);
    solution.routes.push_back(std::move(route));
  }
  return solution;
}

Solution decode_solution(const TopFormulation& formulation, const double* values) {
  Solution solution;
  const int end = formulation.end_node();
  std::vector<char> seen(static_cast<std::size_t>(end + 1), 0);
  for (int first : formulation.arcs_out[0]) {
    if (values[formulation.x_column(first)] <= 0.5) continue;
    Route route;
    int node = formulation.arcs[static_cast<std::size_t>(first)].head;
    // A route cannot be longer than the number of targets; the guard also stops on bad input.
    while (node != end && !seen[static_cast<std::size_t>(node)]) {
      seen[static_cast<std::size_t>(node)] = 1;
      route.targets.push_back(formulation.node_of[static_cast<std::size_t>(node)]);
      int next = -1;
      for (int arc : formulation.arcs_out[static_cast<std::size_t>(node)]) {
        if (values[formulation.x_column(arc)] > 0.5) {
          next = formulation.arcs[static_cast<std::size_t>(arc)].head;
          break;
        }
      }
      if (next < 0) break;
      node = next;
    }
    solution.routes.push_back(std::move(route));
  }
  return solution;
}

}  // namespace uavcover::mip
