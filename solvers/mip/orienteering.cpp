#include "solvers/mip/orienteering.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <utility>

// CbcModel.hpp first: the other CBC headers rely on its declarations.
#include <CbcModel.hpp>

#include <CbcCutGenerator.hpp>
#include <CoinPackedVector.hpp>
#include <OsiCuts.hpp>
#include <OsiRowCut.hpp>

#include "solvers/lp_rows.h"
#include "solvers/mip/top_cuts.h"

namespace uavcover::mip {
namespace {

constexpr double kIntegralTolerance = 1e-5;
// Smallest violation worth a cut at fractional points (as for the arc model's cuts).
constexpr double kFractionalViolation = 0.02;
constexpr double kSupportEpsilon = 1e-6;

int other_end(const Edge& edge, int node) { return edge.first == node ? edge.second : edge.first; }

// The support graph of a point: per node, (neighbour, edge) for every edge above kSupportEpsilon.
std::vector<std::vector<std::pair<int, int>>> support(const OrienteeringModel& model, const double* values) {
  std::vector<std::vector<std::pair<int, int>>> adjacent(model.edges_at.size());
  for (std::size_t e = 0; e < model.edges.size(); ++e) {
    if (values[model.x_column(static_cast<int>(e))] <= kSupportEpsilon) continue;
    adjacent[static_cast<std::size_t>(model.edges[e].first)].push_back({model.edges[e].second, static_cast<int>(e)});
    adjacent[static_cast<std::size_t>(model.edges[e].second)].push_back({model.edges[e].first, static_cast<int>(e)});
  }
  return adjacent;
}

// Nodes joined to `from` in the support graph.
std::vector<char> component_of(const std::vector<std::vector<std::pair<int, int>>>& adjacent, int from) {
  std::vector<char> in(adjacent.size(), 0);
  std::vector<int> stack{from};
  in[static_cast<std::size_t>(from)] = 1;
  while (!stack.empty()) {
    const int node = stack.back();
    stack.pop_back();
    for (const auto& [next, edge] : adjacent[static_cast<std::size_t>(node)]) {
      if (!in[static_cast<std::size_t>(next)]) {
        in[static_cast<std::size_t>(next)] = 1;
        stack.push_back(next);
      }
    }
  }
  return in;
}

// x(δ(S)) − 2 y_i ≥ 0 for the target i of S with the largest y; returns whether a new cut was added.
bool add_subtour_cut(const OrienteeringModel& model, const double* values, const std::vector<char>& in_set,
                     double min_violation, OsiCuts& cuts) {
  int strongest = -1;
  for (int t = 1; t <= model.formulation->num_targets(); ++t) {
    if (in_set[static_cast<std::size_t>(t)] &&
        (strongest < 0 || values[model.y_column(t)] > values[model.y_column(strongest)])) {
      strongest = t;
    }
  }
  if (strongest < 0) return false;
  std::vector<int> columns;
  std::vector<double> coefficients;
  double crossing = 0.0;
  for (std::size_t e = 0; e < model.edges.size(); ++e) {
    if (in_set[static_cast<std::size_t>(model.edges[e].first)] != in_set[static_cast<std::size_t>(model.edges[e].second)]) {
      columns.push_back(model.x_column(static_cast<int>(e)));
      coefficients.push_back(1.0);
      crossing += values[model.x_column(static_cast<int>(e))];
    }
  }
  if (2.0 * values[model.y_column(strongest)] - crossing < min_violation) return false;
  columns.push_back(model.y_column(strongest));
  coefficients.push_back(-2.0);
  return insert_cut(cuts, columns, coefficients, 0.0, COIN_DBL_MAX);
}

// Maximum flow from the base to `sink` over the support (undirected: capacity x_e both ways),
// stopped once it reaches `enough`. On return `source_side` marks the nodes the base reaches in the
// residual graph (when the flow is below `enough`, the minimum cut's source side).
double max_flow_from_base(const std::vector<std::vector<std::pair<int, int>>>& adjacent, const OrienteeringModel& model,
                          const double* values, int sink, double enough, std::vector<double>& residual,
                          std::vector<char>& source_side) {
  const std::size_t nodes = adjacent.size();
  const auto at = [nodes](int from, int to) { return static_cast<std::size_t>(from) * nodes + static_cast<std::size_t>(to); };
  for (std::size_t node = 0; node < nodes; ++node) {
    for (const auto& [next, edge] : adjacent[node]) residual[at(static_cast<int>(node), next)] = values[model.x_column(edge)];
  }
  std::vector<int> parent(nodes);
  std::vector<int> queue;
  double flow = 0.0;
  for (;;) {
    std::fill(parent.begin(), parent.end(), -1);
    parent[0] = 0;
    queue.assign(1, 0);
    for (std::size_t head = 0; head < queue.size(); ++head) {
      const int from = queue[head];
      for (const auto& [next, edge] : adjacent[static_cast<std::size_t>(from)]) {
        if (parent[static_cast<std::size_t>(next)] < 0 && residual[at(from, next)] > kSupportEpsilon) {
          parent[static_cast<std::size_t>(next)] = from;
          queue.push_back(next);
        }
      }
    }
    if (parent[static_cast<std::size_t>(sink)] < 0 || flow >= enough) break;
    flow += augment_from_base(residual, parent, sink, enough - flow, at);
  }
  source_side.assign(nodes, 0);
  for (std::size_t node = 0; node < nodes; ++node) source_side[node] = parent[node] >= 0 ? 1 : 0;
  // Clear what was written, for the next call.
  for (std::size_t node = 0; node < nodes; ++node) {
    for (const auto& [next, edge] : adjacent[node]) {
      residual[at(static_cast<int>(node), next)] = 0.0;
      residual[at(next, static_cast<int>(node))] = 0.0;
    }
  }
  return flow;
}

// Generalised subtour elimination: every visited target is joined to the base by two edge-disjoint
// paths' worth of x. Targets off the base's support component get their component as S at once;
// the others a minimum cut from the base.
void separate_subtours(const OrienteeringModel& model, const double* values, double min_violation, OsiCuts& cuts,
                       OrienteeringCounters& counters) {
  const int targets = model.formulation->num_targets();
  const auto adjacent = support(model, values);
  std::vector<char> covered(adjacent.size(), 0);
  const std::vector<char> with_base = component_of(adjacent, 0);
  std::vector<int> order;
  for (int t = 1; t <= targets; ++t) {
    if (values[model.y_column(t)] * 2.0 >= min_violation) order.push_back(t);
  }
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return values[model.y_column(a)] > values[model.y_column(b)]; });
  for (int t : order) {
    if (with_base[static_cast<std::size_t>(t)] || covered[static_cast<std::size_t>(t)]) continue;
    const std::vector<char> in_set = component_of(adjacent, t);
    for (std::size_t node = 0; node < in_set.size(); ++node) covered[node] |= in_set[node];
    if (add_subtour_cut(model, values, in_set, min_violation, cuts)) ++counters.subtour;
  }
  std::vector<double> residual(adjacent.size() * adjacent.size(), 0.0);
  std::vector<char> source_side;
  for (int t : order) {
    if (!with_base[static_cast<std::size_t>(t)] || covered[static_cast<std::size_t>(t)]) continue;
    const double demand = 2.0 * values[model.y_column(t)];
    const double flow = max_flow_from_base(adjacent, model, values, t, demand - min_violation + 1e-9, residual, source_side);
    if (flow >= demand - min_violation) continue;
    std::vector<char> in_set(source_side.size());
    for (std::size_t node = 0; node < in_set.size(); ++node) in_set[node] = source_side[node] ? 0 : 1;
    for (std::size_t node = 0; node < in_set.size(); ++node) covered[node] |= in_set[node];
    if (add_subtour_cut(model, values, in_set, min_violation, cuts)) ++counters.subtour;
  }
}

// x_e ≤ y_i for a target end i of an edge between targets (the degree rows allow x_e = 1 with
// y_i = 1/2); depot edges need none, x_{0i} ≤ x(δ(i)) = 2 y_i.
void separate_logical(const OrienteeringModel& model, const double* values, OsiCuts& cuts, OrienteeringCounters& counters) {
  std::vector<int> columns(2);
  std::vector<double> coefficients{1.0, -1.0};
  for (std::size_t e = static_cast<std::size_t>(model.formulation->num_targets()); e < model.edges.size(); ++e) {
    const double x = values[model.x_column(static_cast<int>(e))];
    if (x <= kFractionalViolation) continue;
    for (int end : {model.edges[e].first, model.edges[e].second}) {
      if (x - values[model.y_column(end)] <= kFractionalViolation) continue;
      columns = {model.x_column(static_cast<int>(e)), model.y_column(end)};
      if (insert_cut(cuts, columns, coefficients, -COIN_DBL_MAX, 0.0)) ++counters.logical;
    }
  }
}

}  // namespace

bool symmetric_closed_tours(const TopFormulation& f, const Instance& instance) {
  if (!instance.closed_tours() || f.num_targets() == 0) return false;
  const NodeIndex start = Instance::start_depot();
  const NodeIndex end = instance.end_depot();
  for (int t = 1; t <= f.num_targets(); ++t) {
    const NodeIndex a = f.node_of[static_cast<std::size_t>(t)];
    const Distance out = instance.distance(start, a);
    if (instance.distance(a, start) != out || instance.distance(a, end) != out || instance.distance(end, a) != out) {
      return false;
    }
    for (int u = t + 1; u <= f.num_targets(); ++u) {
      const NodeIndex b = f.node_of[static_cast<std::size_t>(u)];
      if (instance.distance(a, b) != instance.distance(b, a)) return false;
    }
  }
  return true;
}

bool orienteering_model_applies(const TopFormulation& f, const Instance& instance) {
  return f.uavs == 1 && symmetric_closed_tours(f, instance);
}

OrienteeringModel build_orienteering_model(const TopFormulation& f) {
  OrienteeringModel model;
  model.formulation = &f;
  const int targets = f.num_targets();
  model.edges_at.assign(static_cast<std::size_t>(targets) + 1, {});
  const auto add = [&model](int first, int second, Distance length) {
    model.edges_at[static_cast<std::size_t>(first)].push_back(static_cast<int>(model.edges.size()));
    model.edges_at[static_cast<std::size_t>(second)].push_back(static_cast<int>(model.edges.size()));
    model.edges.push_back({first, second, length});
  };
  // Depot edges in target order: every reachable target has its arc out of the base.
  std::vector<Distance> depot_length(static_cast<std::size_t>(targets) + 1, 0.0);
  for (int arc : f.arcs_out[0]) depot_length[static_cast<std::size_t>(f.arcs[static_cast<std::size_t>(arc)].head)] = f.arcs[static_cast<std::size_t>(arc)].length;
  for (int t = 1; t <= targets; ++t) add(0, t, depot_length[static_cast<std::size_t>(t)]);
  // An edge between targets wherever an arc runs either way (twins keep one direction only).
  std::vector<std::vector<char>> joined(static_cast<std::size_t>(targets) + 1,
                                        std::vector<char>(static_cast<std::size_t>(targets) + 1, 0));
  std::vector<std::vector<Distance>> length(static_cast<std::size_t>(targets) + 1,
                                            std::vector<Distance>(static_cast<std::size_t>(targets) + 1, 0.0));
  for (const Arc& arc : f.arcs) {
    if (!f.is_target(arc.tail) || !f.is_target(arc.head)) continue;
    const int first = std::min(arc.tail, arc.head);
    const int second = std::max(arc.tail, arc.head);
    joined[static_cast<std::size_t>(first)][static_cast<std::size_t>(second)] = 1;
    length[static_cast<std::size_t>(first)][static_cast<std::size_t>(second)] = arc.length;
  }
  for (int t = 1; t <= targets; ++t) {
    for (int u = t + 1; u <= targets; ++u) {
      if (joined[static_cast<std::size_t>(t)][static_cast<std::size_t>(u)]) add(t, u, length[static_cast<std::size_t>(t)][static_cast<std::size_t>(u)]);
    }
  }
  return model;
}

OsiClpSolverInterface build_orienteering_lp(const OrienteeringModel& model) {
  const TopFormulation& f = *model.formulation;
  const int columns = model.num_columns();
  const int targets = f.num_targets();
  std::vector<double> lower(static_cast<std::size_t>(columns), 0.0);
  std::vector<double> upper(static_cast<std::size_t>(columns), 1.0);
  std::vector<double> cost(static_cast<std::size_t>(columns), 0.0);
  // 0 -> i -> 0 flies the depot edge twice.
  for (int t = 1; t <= targets; ++t) upper[static_cast<std::size_t>(model.x_column(t - 1))] = 2.0;
  for (int t = 1; t <= targets; ++t) cost[static_cast<std::size_t>(model.y_column(t))] = -static_cast<double>(f.score[static_cast<std::size_t>(t)]);
  LpRows rows;
  for (int t = 1; t <= targets; ++t) {
    CoinPackedVector degree;
    for (int e : model.edges_at[static_cast<std::size_t>(t)]) degree.insert(model.x_column(e), 1.0);
    degree.insert(model.y_column(t), -2.0);
    rows.add(degree, 0.0, 0.0);
  }
  CoinPackedVector base;
  for (int e : model.edges_at[0]) base.insert(model.x_column(e), 1.0);
  rows.add(base, -COIN_DBL_MAX, 2.0);
  CoinPackedVector budget;
  for (std::size_t e = 0; e < model.edges.size(); ++e) budget.insert(model.x_column(static_cast<int>(e)), model.edges[e].length);
  rows.add(budget, -COIN_DBL_MAX, f.range_limit);
  OsiClpSolverInterface lp;
  rows.load_into(lp, columns, lower.data(), upper.data(), cost.data());
  for (int column = 0; column < columns; ++column) lp.setInteger(column);
  return lp;
}

bool encode_orienteering_route(const OrienteeringModel& model, const std::vector<int>& route, std::vector<double>& values) {
  values.assign(static_cast<std::size_t>(model.num_columns()), 0.0);
  if (route.empty()) return true;
  const auto edge_between = [&model](int a, int b) {
    for (int e : model.edges_at[static_cast<std::size_t>(a)]) {
      if (other_end(model.edges[static_cast<std::size_t>(e)], a) == b) return e;
    }
    return -1;
  };
  int previous = 0;
  std::vector<int> stops = route;
  stops.push_back(0);
  for (int node : stops) {
    if (node != 0) {
      double& y = values[static_cast<std::size_t>(model.y_column(node))];
      if (y != 0.0) return false;
      y = 1.0;
    }
    const int e = edge_between(previous, node);
    if (e < 0) return false;
    values[static_cast<std::size_t>(model.x_column(e))] += 1.0;
    previous = node;
  }
  return true;
}

std::vector<int> decode_orienteering_route(const OrienteeringModel& model, const double* values) {
  std::vector<int> route;
  const int first_edge = [&] {
    for (int e : model.edges_at[0]) {
      if (values[model.x_column(e)] > 0.5) return e;
    }
    return -1;
  }();
  if (first_edge < 0) return route;
  std::vector<char> used(model.edges.size(), 0);
  used[static_cast<std::size_t>(first_edge)] = 1;
  int node = model.edges[static_cast<std::size_t>(first_edge)].second;
  if (values[model.x_column(first_edge)] > 1.5) return {node};
  while (node != 0 && static_cast<int>(route.size()) < model.formulation->num_targets()) {
    route.push_back(node);
    int next_edge = -1;
    for (int e : model.edges_at[static_cast<std::size_t>(node)]) {
      if (!used[static_cast<std::size_t>(e)] && values[model.x_column(e)] > 0.5) {
        next_edge = e;
        break;
      }
    }
    if (next_edge < 0) break;
    used[static_cast<std::size_t>(next_edge)] = 1;
    node = other_end(model.edges[static_cast<std::size_t>(next_edge)], node);
  }
  return route;
}

int separate_orienteering_candidate(const OrienteeringModel& model, const Instance& instance, const double* values,
                                    OsiCuts& cuts, OrienteeringCounters& counters) {
  const int before = cuts.sizeRowCuts();
  // Cycles away from the base: x(δ(S)) = 0 < 2 y_i for the cycle's targets.
  separate_subtours(model, values, 0.5, cuts, counters);
  if (cuts.sizeRowCuts() > before) return cuts.sizeRowCuts() - before;
  // The route through the base must fit the range exactly (the budget row holds only within LP
  // tolerances): if not, not all of its edges can be flown together.
  const std::vector<int> route = decode_orienteering_route(model, values);
  if (route.empty()) return 0;
  Route global;
  for (int t : route) global.targets.push_back(model.formulation->node_of[static_cast<std::size_t>(t)]);
  if (fits_range(route_length(instance, global), instance.flight_range())) return 0;
  std::vector<double> tour;
  encode_orienteering_route(model, route, tour);
  std::vector<int> columns;
  std::vector<double> coefficients;
  double flown = 0.0;
  for (std::size_t e = 0; e < model.edges.size(); ++e) {
    const double times = tour[static_cast<std::size_t>(model.x_column(static_cast<int>(e)))];
    if (times <= 0.0) continue;
    columns.push_back(model.x_column(static_cast<int>(e)));
    coefficients.push_back(1.0);
    flown += times;
  }
  if (insert_cut(cuts, columns, coefficients, -COIN_DBL_MAX, flown - 1.0)) ++counters.infeasible_route;
  return cuts.sizeRowCuts() - before;
}

void separate_orienteering_fractional(const OrienteeringModel& model, const double* values, OsiCuts& cuts,
                                      OrienteeringCounters& counters) {
  separate_logical(model, values, cuts, counters);
  separate_subtours(model, values, kFractionalViolation, cuts, counters);
  separate_conflict_cliques(*model.formulation, values, [&model](int t) { return model.y_column(t); }, cuts,
                            counters.clique);
}

OrienteeringCutGenerator::OrienteeringCutGenerator(const OrienteeringModel* model, const Instance* instance,
                                                   const Deadline* deadline, std::shared_ptr<OrienteeringCounters> counters)
    : model_(model), instance_(instance), deadline_(deadline), counters_(std::move(counters)) {
  setGlobalCuts(true);
}

CglCutGenerator* OrienteeringCutGenerator::clone() const { return new OrienteeringCutGenerator(*this); }

void OrienteeringCutGenerator::generateCuts(const OsiSolverInterface& solver, OsiCuts& cuts, const CglTreeInfo /*info*/) {
  ++counters_->calls;
  const double* values = solver.getColSolution();
  bool integral = true;
  for (int column = 0; column < model_->num_columns() && integral; ++column) {
    integral = std::abs(values[column] - std::round(values[column])) <= kIntegralTolerance;
  }
  if (integral) {
    separate_orienteering_candidate(*model_, *instance_, values, cuts, *counters_);
    return;
  }
  if (deadline_->expired()) return;
  separate_orienteering_fractional(*model_, values, cuts, *counters_);
}

RootCuts run_root_cut_loop(OsiClpSolverInterface& lp, const OrienteeringModel& model, const Instance& instance,
                           const Deadline& deadline, OrienteeringCounters& counters, const ExtraSeparator& extra) {
  constexpr int kMaxPasses = 300;
  constexpr int kStallPasses = 10;
  constexpr double kStall = 1e-6;
  RootCuts root;
  lp.messageHandler()->setLogLevel(0);
  std::vector<double> history;
  for (int pass = 0; pass < kMaxPasses && !deadline.expired(); ++pass) {
    solve_lp_within(lp, deadline, [&lp, pass] { pass == 0 ? lp.initialSolve() : lp.resolve(); });
    if (!lp.isProvenOptimal() || deadline.expired()) break;
    root.bound = lp.getObjValue();
    if (pass == 0) root.plain = root.bound;
    root.passes = pass + 1;
    history.push_back(root.bound);
    if (history.size() > kStallPasses && history.back() - history[history.size() - 1 - kStallPasses] < kStall) break;
    const double* values = lp.getColSolution();
    bool integral = true;
    for (int column = 0; column < model.num_columns() && integral; ++column) {
      integral = std::abs(values[column] - std::round(values[column])) <= kIntegralTolerance;
    }
    OsiCuts cuts;
    if (integral) {
      separate_orienteering_candidate(model, instance, values, cuts, counters);
    } else {
      separate_orienteering_fractional(model, values, cuts, counters);
    }
    if (extra) extra(values, cuts);
    if (cuts.sizeRowCuts() == 0) break;
    for (int k = 0; k < cuts.sizeRowCuts(); ++k) {
      const OsiRowCut& cut = cuts.rowCut(k);
      lp.addRow(cut.row(), cut.lb(), cut.ub());
    }
    root.rows_added += cuts.sizeRowCuts();
  }
  return root;
}

PhaseOutcome solve_orienteering_phase(OsiClpSolverInterface lp, const OrienteeringPhaseSetup& setup) {
  CbcPhase phase;
  phase.deadline = setup.deadline;
  phase.log = setup.log;
  phase.start = setup.start;
  phase.start_objective = setup.start_objective;
  phase.cutoff_increment = setup.cutoff_increment;
  phase.report = setup.report;
  phase.add_generators = [&setup](CbcModel& model) {
    OrienteeringCutGenerator generator(setup.model, setup.instance, setup.deadline, setup.counters);
    model.addCutGenerator(&generator, 1, "orienteering", true, true);
    CbcCutGenerator* added = model.cutGenerator(model.numberCutGenerators() - 1);
    added->setGlobalCuts(true);
    added->setMustCallAgain(true);
  };
  phase.check_candidate = [&setup](const double* values, OsiCuts& cuts) {
    return separate_orienteering_candidate(*setup.model, *setup.instance, values, cuts, *setup.counters);
  };
  phase.count_rejected = [&setup] { ++setup.counters->rejected_incumbents; };
  return solve_cbc_phase(std::move(lp), phase);
}

}  // namespace uavcover::mip
