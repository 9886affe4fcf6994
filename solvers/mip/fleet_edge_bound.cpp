#include "solvers/mip/fleet_edge_bound.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <OsiClpSolverInterface.hpp>
#include <OsiCuts.hpp>
#include <OsiRowCut.hpp>

#include "solvers/lp_deadline.h"
#include "solvers/mip/orienteering.h"
#include "solvers/mip/top_cuts.h"

namespace uavcover::mip {
namespace {

double seconds_since(std::chrono::steady_clock::time_point started) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
}

// The cuts of the one-route model read the fleet size (conflict cliques: Σ_C y <= m): they must
// see one UAV, since Q is the polytope of a single route.
TopFormulation one_route(const TopFormulation& f) {
  TopFormulation single = f;
  single.uavs = 1;
  return single;
}

constexpr double kBudgetViolation = 1e-4;  // relative to the range
constexpr double kSupport = 1e-6;

// Route budget cuts: a route crossing the boundary of a target set S 2k times flies every edge
// inside S and across it within its range, and k >= 1 when it crosses at all, so
//     Σ_{e ∈ E(S) ∪ δ(S)} d_e x_e <= FR⁺ · x(δ(S)) / 2          (k = 0: both sides 0)
// holds for every route (S = every target: the range per route, Σ d x <= FR⁺ x(δ(0)) / 2). Unlike
// the budget row it is homogeneous, so it also cuts the points y <= 1/m that a long route scaled
// down by m makes. Candidate sets: all targets, and each component of the support without the base.
void separate_route_budgets(const OrienteeringModel& model, const double* values, OsiCuts& cuts, long long& added) {
  const int targets = model.formulation->num_targets();
  const double range = model.formulation->range_limit;
  std::vector<std::vector<int>> adjacent(static_cast<std::size_t>(targets) + 1);
  for (std::size_t e = 0; e < model.edges.size(); ++e) {
    const Edge& edge = model.edges[e];
    if (edge.first == 0 || values[model.x_column(static_cast<int>(e))] <= kSupport) continue;
    adjacent[static_cast<std::size_t>(edge.first)].push_back(edge.second);
    adjacent[static_cast<std::size_t>(edge.second)].push_back(edge.first);
  }
  std::vector<int> component(static_cast<std::size_t>(targets) + 1, -1);
  std::vector<std::vector<char>> sets;
  sets.emplace_back(static_cast<std::size_t>(targets) + 1, 1);
  sets.back()[0] = 0;
  for (int t = 1; t <= targets; ++t) {
    if (component[static_cast<std::size_t>(t)] >= 0 || values[model.y_column(t)] <= kSupport) continue;
    std::vector<char> in(static_cast<std::size_t>(targets) + 1, 0);
    std::vector<int> stack{t};
    component[static_cast<std::size_t>(t)] = static_cast<int>(sets.size());
    in[static_cast<std::size_t>(t)] = 1;
    while (!stack.empty()) {
      const int node = stack.back();
      stack.pop_back();
      for (int next : adjacent[static_cast<std::size_t>(node)]) {
        if (component[static_cast<std::size_t>(next)] < 0) {
          component[static_cast<std::size_t>(next)] = static_cast<int>(sets.size());
          in[static_cast<std::size_t>(next)] = 1;
          stack.push_back(next);
        }
      }
    }
    sets.push_back(std::move(in));
  }
  std::vector<int> columns;
  std::vector<double> coefficients;
  for (const std::vector<char>& in : sets) {
    columns.clear();
    coefficients.clear();
    double slack = 0.0;  // lhs − rhs at the point
    for (std::size_t e = 0; e < model.edges.size(); ++e) {
      const Edge& edge = model.edges[e];
      const bool first = in[static_cast<std::size_t>(edge.first)] != 0;
      const bool second = in[static_cast<std::size_t>(edge.second)] != 0;
      if (!first && !second) continue;
      const double coefficient = first && second ? edge.length : edge.length - range / 2.0;
      if (coefficient == 0.0) continue;
      columns.push_back(model.x_column(static_cast<int>(e)));
      coefficients.push_back(coefficient);
      slack += coefficient * values[model.x_column(static_cast<int>(e))];
    }
    if (slack > kBudgetViolation * std::max(1.0, range) && insert_cut(cuts, columns, coefficients, -COIN_DBL_MAX, 0.0)) {
      ++added;
    }
  }
}

// The root loop of orienteering.h with the route budget cuts besides.
RootCuts cut_loop(OsiClpSolverInterface& lp, const OrienteeringModel& model, const Instance& instance,
                  const Deadline& deadline, long long& budget_cuts) {
  OrienteeringCounters counters;
  return run_root_cut_loop(lp, model, instance, deadline, counters, [&](const double* values, OsiCuts& cuts) {
    separate_route_budgets(model, values, cuts, budget_cuts);
  });
}

// max Σ prize_i y_i over Q after the cut loop (+infinity when no LP was solved to optimality).
double maximise(OsiClpSolverInterface& lp, const OrienteeringModel& model, const Instance& instance,
                const std::vector<double>& prize, const Deadline& deadline, int& passes, long long& budget_cuts) {
  for (int t = 1; t <= model.formulation->num_targets(); ++t) lp.setObjCoeff(model.y_column(t), -prize[static_cast<std::size_t>(t)]);
  const RootCuts root = cut_loop(lp, model, instance, deadline, budget_cuts);
  passes = root.passes;
  if (!std::isfinite(root.bound)) return std::numeric_limits<double>::infinity();
  return -root.bound;
}

}  // namespace

nlohmann::json FleetEdgeBound::to_json() const {
  const auto finite = [](double value) { return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr); };
  nlohmann::json json = {{"method", "scaled-edge-lp"}, {"bound", finite(bound)}, {"plain", finite(plain)},
                         {"passes", passes},           {"rows", rows},           {"budget_cuts", budget_cuts},
                         {"time_s", time_s}};
  if (lagrangian_passes > 0) {
    json["lagrangian"] = finite(lagrangian);
    json["lagrangian_route_bound"] = finite(lagrangian_route_bound);
    json["lagrangian_passes"] = lagrangian_passes;
    json["lagrangian_time_s"] = lagrangian_time_s;
  }
  return json;
}

FleetEdgeBound compute_fleet_edge_bound(const TopFormulation& f, const Instance& instance,
                                        const std::vector<double>& duals, const Deadline& deadline) {
  const auto started = std::chrono::steady_clock::now();
  FleetEdgeBound result;
  const TopFormulation single = one_route(f);
  const OrienteeringModel model = build_orienteering_model(single);
  OsiClpSolverInterface lp = build_orienteering_lp(model);
  const int targets = f.num_targets();
  const double fleet = static_cast<double>(std::max(1, f.uavs));
  // The scaled LP: y_i <= 1/m, the prizes the scores.
  for (int t = 1; t <= targets; ++t) lp.setColUpper(model.y_column(t), 1.0 / fleet);
  std::vector<double> score(static_cast<std::size_t>(targets) + 1, 0.0);
  for (int t = 1; t <= targets; ++t) score[static_cast<std::size_t>(t)] = static_cast<double>(f.score[static_cast<std::size_t>(t)]);
  for (int t = 1; t <= targets; ++t) lp.setObjCoeff(model.y_column(t), -score[static_cast<std::size_t>(t)]);
  {
    const int rows_before = lp.getNumRows();
    const RootCuts root = cut_loop(lp, model, instance, deadline, result.budget_cuts);
    result.passes = root.passes;
    result.rows = lp.getNumRows() - rows_before;
    if (std::isfinite(root.bound)) result.bound = -root.bound * fleet;
    if (std::isfinite(root.plain)) result.plain = -root.plain * fleet;
  }
  result.time_s = seconds_since(started);
  if (duals.size() > static_cast<std::size_t>(targets) && !deadline.expired()) {
    const auto lagrangian_started = std::chrono::steady_clock::now();
    for (int t = 1; t <= targets; ++t) lp.setColUpper(model.y_column(t), 1.0);
    std::vector<double> prize(score.size(), 0.0);
    double dual_total = 0.0;
    for (int t = 1; t <= targets; ++t) {
      const double pi = std::max(0.0, duals[static_cast<std::size_t>(t)]);  // clipped: a dual-feasible point
      dual_total += pi;
      prize[static_cast<std::size_t>(t)] = score[static_cast<std::size_t>(t)] - pi;
    }
    const double upper = maximise(lp, model, instance, prize, deadline, result.lagrangian_passes, result.budget_cuts);
    if (std::isfinite(upper)) {
      result.lagrangian_route_bound = upper;
      result.lagrangian = dual_total + fleet * std::max(0.0, upper);
    }
    result.lagrangian_time_s = seconds_since(lagrangian_started);
  }
  return result;
}

double route_profit_upper_bound(const TopFormulation& f, const Instance& instance, const std::vector<double>& prize,
                                const Deadline& deadline) {
  const TopFormulation single = one_route(f);
  const OrienteeringModel model = build_orienteering_model(single);
  OsiClpSolverInterface lp = build_orienteering_lp(model);
  int passes = 0;
  long long budget_cuts = 0;
  return std::max(0.0, maximise(lp, model, instance, prize, deadline, passes, budget_cuts));
}

}  // namespace uavcover::mip
