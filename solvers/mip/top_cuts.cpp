#include "solvers/mip/top_cuts.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>
#include <vector>

#include <OsiCuts.hpp>
#include <OsiRowCut.hpp>
#include <OsiSolverInterface.hpp>

namespace uavcover::mip {
namespace {

// A point is treated as a candidate solution when every x and y is this close to an integer.
constexpr double kIntegralTolerance = 1e-5;
// Smallest violation worth a cut at fractional points (smaller ones only slow the LP down).
constexpr double kFractionalViolation = 0.02;
constexpr double kSupportEpsilon = 1e-6;

// Maximum flow from node 0 to `sink` on a dense residual matrix, stopping early once `enough` is
// reached. Leaves the residual capacities in `residual`.
double max_flow(std::vector<double>& residual, int nodes, int sink, double enough) {
  const auto at = [nodes](int from, int to) {
    return static_cast<std::size_t>(from) * static_cast<std::size_t>(nodes) + static_cast<std::size_t>(to);
  };
  double flow = 0.0;
  std::vector<int> parent(static_cast<std::size_t>(nodes));
  std::vector<int> queue;
  queue.reserve(static_cast<std::size_t>(nodes));
  while (flow < enough) {
    std::fill(parent.begin(), parent.end(), -1);
    parent[0] = 0;
    queue.clear();
    queue.push_back(0);
    for (std::size_t head = 0; head < queue.size() && parent[static_cast<std::size_t>(sink)] < 0; ++head) {
      const int from = queue[head];
      for (int to = 0; to < nodes; ++to) {
        if (parent[static_cast<std::size_t>(to)] < 0 && residual[at(from, to)] > kSupportEpsilon) {
          parent[static_cast<std::size_t>(to)] = from;
          queue.push_back(to);
        }
      }
    }
    if (parent[static_cast<std::size_t>(sink)] < 0) break;
    flow += augment_from_base(residual, parent, sink, enough - flow, at);
  }
  return flow;
}

void separate_connectivity(const TopFormulation& f, const double* values, double min_violation,
                           OsiCuts& cuts, CutCounters& counters) {
  const int nodes = f.end_node() + 1;
  const int end = f.end_node();
  std::vector<double> capacity(static_cast<std::size_t>(nodes) * static_cast<std::size_t>(nodes), 0.0);
  for (std::size_t a = 0; a < f.arcs.size(); ++a) {
    const double x = values[f.x_column(static_cast<int>(a))];
    if (x > kSupportEpsilon) {
      capacity[static_cast<std::size_t>(f.arcs[a].tail) * static_cast<std::size_t>(nodes) +
               static_cast<std::size_t>(f.arcs[a].head)] += x;
    }
  }
  std::vector<int> order;
  for (int t = 1; t <= f.num_targets(); ++t) {
    if (values[f.y_column(t)] >= min_violation) order.push_back(t);
  }
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return values[f.y_column(a)] > values[f.y_column(b)]; });

  std::vector<char> covered(static_cast<std::size_t>(nodes), 0);
  std::vector<double> residual;
  std::vector<char> source_side(static_cast<std::size_t>(nodes));
  std::vector<int> columns;
  std::vector<double> coefficients;
  const std::size_t max_cuts = static_cast<std::size_t>(f.num_targets());
  std::size_t added = 0;
  for (int target : order) {
    if (covered[static_cast<std::size_t>(target)] || added >= max_cuts) continue;
    const double demand = values[f.y_column(target)];
    residual = capacity;
    const double flow = max_flow(residual, nodes, target, demand - min_violation + 1e-9);
    if (flow >= demand - min_violation) continue;
    // S = nodes the start depot cannot reach in the residual graph, without the end depot.
    std::fill(source_side.begin(), source_side.end(), 0);
    std::vector<int> stack{0};
    source_side[0] = 1;
    while (!stack.empty()) {
      const int from = stack.back();
      stack.pop_back();
      for (int to = 0; to < nodes; ++to) {
        if (!source_side[static_cast<std::size_t>(to)] &&
            residual[static_cast<std::size_t>(from) * static_cast<std::size_t>(nodes) +
                     static_cast<std::size_t>(to)] > kSupportEpsilon) {
          source_side[static_cast<std::size_t>(to)] = 1;
          stack.push_back(to);
        }
      }
    }
    const auto in_set = [&](int node) { return node != end && !source_side[static_cast<std::size_t>(node)]; };
    // The strongest member: the target of S with the largest y.
    int strongest = target;
    for (int t = 1; t <= f.num_targets(); ++t) {
      if (in_set(t)) {
        covered[static_cast<std::size_t>(t)] = 1;
        if (values[f.y_column(t)] > values[f.y_column(strongest)]) strongest = t;
      }
    }
    columns.clear();
    coefficients.clear();
    double inflow = 0.0;
    for (std::size_t a = 0; a < f.arcs.size(); ++a) {
      if (!in_set(f.arcs[a].tail) && in_set(f.arcs[a].head)) {
        columns.push_back(f.x_column(static_cast<int>(a)));
        coefficients.push_back(1.0);
        inflow += values[f.x_column(static_cast<int>(a))];
      }
    }
    if (values[f.y_column(strongest)] - inflow < min_violation) continue;
    columns.push_back(f.y_column(strongest));
    coefficients.push_back(-1.0);
    if (insert_cut(cuts, columns, coefficients, 0.0, COIN_DBL_MAX)) {
      ++counters.connectivity;
      ++added;
    }
  }
}

void check_route_lengths(const TopFormulation& f, const Instance& instance, const double* values,
                         OsiCuts& cuts, CutCounters& counters) {
  const int end = f.end_node();
  std::vector<int> columns;
  std::vector<double> coefficients;
  for (int first : f.arcs_out[0]) {
    if (values[f.x_column(first)] <= 0.5) continue;
    columns.assign(1, f.x_column(first));
    Distance length = f.arcs[static_cast<std::size_t>(first)].length;
    int node = f.arcs[static_cast<std::size_t>(first)].head;
    while (node != end && static_cast<int>(columns.size()) <= f.num_targets()) {
      int next_arc = -1;
      for (int arc : f.arcs_out[static_cast<std::size_t>(node)]) {
        if (values[f.x_column(arc)] > 0.5) {
          next_arc = arc;
          break;
        }
      }
      if (next_arc < 0) break;
      columns.push_back(f.x_column(next_arc));
      length += f.arcs[static_cast<std::size_t>(next_arc)].length;
      node = f.arcs[static_cast<std::size_t>(next_arc)].head;
    }
    if (node != end || fits_range(length, instance.flight_range())) continue;
    coefficients.assign(columns.size(), 1.0);
    if (insert_cut(cuts, columns, coefficients, -COIN_DBL_MAX, static_cast<double>(columns.size()) - 1.0)) {
      ++counters.infeasible_path;
    }
  }
}

}  // namespace

// Inserts the cut unless CBC already holds the same one; returns whether it was new.
bool insert_cut(OsiCuts& cuts, std::vector<int>& columns, std::vector<double>& coefficients,
                double lower, double upper) {
  OsiRowCut cut;
  cut.setRow(static_cast<int>(columns.size()), columns.data(), coefficients.data());
  cut.setLb(lower);
  cut.setUb(upper);
  cut.setGloballyValid(true);
  const int before = cuts.sizeRowCuts();
  cuts.insertIfNotDuplicate(cut);
  return cuts.sizeRowCuts() > before;
}

void separate_conflict_cliques(const TopFormulation& f, const double* values,
                               const std::function<int(int)>& y_column, OsiCuts& cuts, long long& added) {
  const double limit = static_cast<double>(f.uavs);
  std::vector<int> order;
  for (int t = 1; t <= f.num_targets(); ++t) {
    if (values[y_column(t)] > kSupportEpsilon) order.push_back(t);
  }
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return values[y_column(a)] > values[y_column(b)]; });
  const auto conflicts_with_all = [&](int v, const std::vector<int>& clique) {
    return std::all_of(clique.begin(), clique.end(), [&](int u) {
      return f.incompatible[static_cast<std::size_t>(u)][static_cast<std::size_t>(v)] != 0;
    });
  };
  std::vector<int> clique;
  std::vector<int> columns;
  std::vector<double> coefficients;
  for (int seed : order) {
    clique.assign(1, seed);
    double weight = values[y_column(seed)];
    for (int v : order) {
      if (v != seed && conflicts_with_all(v, clique)) {
        clique.push_back(v);
        weight += values[y_column(v)];
      }
    }
    if (weight <= limit + kFractionalViolation) continue;
    // Lift with targets at zero: a larger clique gives a stronger cut elsewhere in the tree.
    for (int t = 1; t <= f.num_targets(); ++t) {
      if (values[y_column(t)] <= kSupportEpsilon && conflicts_with_all(t, clique)) clique.push_back(t);
    }
    std::sort(clique.begin(), clique.end());
    columns.clear();
    for (int t : clique) columns.push_back(y_column(t));
    coefficients.assign(columns.size(), 1.0);
    if (insert_cut(cuts, columns, coefficients, -COIN_DBL_MAX, limit)) ++added;
  }
}

int separate_candidate(const TopFormulation& formulation, const Instance& instance,
                       const double* values, OsiCuts& cuts, CutCounters& counters) {
  const int before = cuts.sizeRowCuts();
  separate_connectivity(formulation, values, 0.5, cuts, counters);
  check_route_lengths(formulation, instance, values, cuts, counters);
  return cuts.sizeRowCuts() - before;
}

TopCutGenerator::TopCutGenerator(const TopFormulation* formulation, const Instance* instance,
                                 CutOptions options, const Deadline* deadline,
                                 std::shared_ptr<CutCounters> counters)
    : formulation_(formulation),
      instance_(instance),
      options_(options),
      deadline_(deadline),
      counters_(std::move(counters)) {
  setGlobalCuts(true);
}

CglCutGenerator* TopCutGenerator::clone() const { return new TopCutGenerator(*this); }

void TopCutGenerator::generateCuts(const OsiSolverInterface& solver, OsiCuts& cuts,
                                   const CglTreeInfo /*info*/) {
  ++counters_->calls;
  const double* values = solver.getColSolution();
  const TopFormulation& f = *formulation_;
  bool integral = true;
  const int binaries = static_cast<int>(f.arcs.size()) + f.num_targets();
  for (int column = 0; column < binaries && integral; ++column) {
    integral = std::abs(values[column] - std::round(values[column])) <= kIntegralTolerance;
  }
  if (integral) {
    // A candidate solution: it must be a set of depot-to-depot routes that truly fit.
    separate_candidate(f, *instance_, values, cuts, *counters_);
    return;
  }
  if (deadline_->expired()) return;
  if (options_.connectivity) separate_connectivity(f, values, kFractionalViolation, cuts, *counters_);
  if (options_.incompatibility) {
    separate_conflict_cliques(f, values, [&f](int t) { return f.y_column(t); }, cuts, counters_->incompatibility);
  }
}

}  // namespace uavcover::mip
