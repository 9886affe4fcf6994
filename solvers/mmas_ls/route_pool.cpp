#include "solvers/mmas_ls/route_pool.h"

#include <algorithm>
#include <cmath>

#include <CbcModel.hpp>
#include <CoinPackedVector.hpp>
#include <OsiClpSolverInterface.hpp>

#include "models/solution.h"
#include "solvers/lp_deadline.h"
#include "solvers/lp_rows.h"

namespace uavcover::mmas_ls {

namespace {
// A route's set of targets: the pool's key.
std::vector<NodeIndex> target_set(std::vector<NodeIndex> targets) {
  std::sort(targets.begin(), targets.end());
  return targets;
}
}  // namespace

RoutePool::RoutePool(std::size_t capacity) : capacity_(std::max<std::size_t>(capacity, 2)) {}

void RoutePool::add(const Plan& plan) {
  for (int r = 0; r < plan.num_routes(); ++r) {
    if (plan.route_size(r) == 0) continue;
    std::vector<NodeIndex> key = target_set(plan.route(r));
    const auto found = index_of_.find(key);
    if (found != index_of_.end()) {
      PooledRoute& known = routes_[found->second];
      if (plan.length(r) < known.length - 1e-9) {
        known.targets = plan.route(r);
        known.length = plan.length(r);
        ++fresh_;
      }
      continue;
    }
    Score score = 0;
    for (NodeIndex t : key) score += plan.instance().score(t);
    index_of_.emplace(std::move(key), routes_.size());
    routes_.push_back({plan.route(r), plan.length(r), score, counter_++});
    ++fresh_;
  }
  if (routes_.size() > capacity_) forget_oldest_half();
}

void RoutePool::forget_oldest_half() {
  std::vector<std::size_t> order(routes_.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(),
            [this](std::size_t a, std::size_t b) { return routes_[a].added > routes_[b].added; });
  order.resize(routes_.size() / 2);
  std::sort(order.begin(), order.end());
  std::vector<PooledRoute> kept;
  kept.reserve(order.size());
  for (std::size_t k : order) kept.push_back(std::move(routes_[k]));
  routes_ = std::move(kept);
  index_of_.clear();
  for (std::size_t k = 0; k < routes_.size(); ++k) index_of_.emplace(target_set(routes_[k].targets), k);
}

std::optional<Plan> RoutePool::recombine(const Plan& incumbent, const Deadline& deadline, int max_nodes) {
  const Instance& instance = incumbent.instance();
  fresh_ = 0;
  if (routes_.empty() || deadline.expired()) return std::nullopt;
  // Columns: one binary per pooled route, then a coverage variable z_t in [0, 1] per target that
  // some pooled route serves. Maximise score, then (with a weight too small to trade any score)
  // minimise the chosen routes' total length.
  std::vector<int> z_column(static_cast<std::size_t>(instance.num_nodes()), -1);
  int columns = static_cast<int>(routes_.size());
  for (const PooledRoute& route : routes_) {
    for (NodeIndex t : route.targets) {
      if (z_column[static_cast<std::size_t>(t)] < 0) z_column[static_cast<std::size_t>(t)] = columns++;
    }
  }
  const double length_weight =
      0.5 / (static_cast<double>(instance.uavs()) * std::max(1.0, instance.flight_range()) + 1.0);
  std::vector<double> lower(static_cast<std::size_t>(columns), 0.0);
  std::vector<double> upper(static_cast<std::size_t>(columns), 1.0);
  std::vector<double> cost(static_cast<std::size_t>(columns), 0.0);
  for (std::size_t r = 0; r < routes_.size(); ++r) cost[r] = length_weight * routes_[r].length;
  for (NodeIndex t = 0; t < instance.num_nodes(); ++t) {
    const int z = z_column[static_cast<std::size_t>(t)];
    if (z >= 0) cost[static_cast<std::size_t>(z)] = -static_cast<double>(instance.score(t));
  }

  LpRows rows;
  CoinPackedVector fleet;
  for (std::size_t r = 0; r < routes_.size(); ++r) fleet.insert(static_cast<int>(r), 1.0);
  rows.add(fleet, -COIN_DBL_MAX, static_cast<double>(instance.uavs()));
  // z_t <= number of chosen routes serving t.
  std::vector<CoinPackedVector> coverage(static_cast<std::size_t>(instance.num_nodes()));
  for (std::size_t r = 0; r < routes_.size(); ++r) {
    for (NodeIndex t : routes_[r].targets) coverage[static_cast<std::size_t>(t)].insert(static_cast<int>(r), -1.0);
  }
  for (NodeIndex t = 0; t < instance.num_nodes(); ++t) {
    const int z = z_column[static_cast<std::size_t>(t)];
    if (z < 0) continue;
    CoinPackedVector& row = coverage[static_cast<std::size_t>(t)];
    row.insert(z, 1.0);
    rows.add(row, -COIN_DBL_MAX, 0.0);
  }
  OsiClpSolverInterface lp;
  lp.messageHandler()->setLogLevel(0);
  rows.load_into(lp, columns, lower.data(), upper.data(), cost.data());
  for (std::size_t r = 0; r < routes_.size(); ++r) lp.setInteger(static_cast<int>(r));

  // The incumbent as CBC's first solution, so that the tree is pruned from the start.
  std::vector<double> start(static_cast<std::size_t>(columns), 0.0);
  double start_cost = 0.0;
  bool have_start = true;
  for (int r = 0; r < incumbent.num_routes() && have_start; ++r) {
    if (incumbent.route_size(r) == 0) continue;
    const std::vector<NodeIndex> key = target_set(incumbent.route(r));
    const auto found = index_of_.find(key);
    if (found == index_of_.end()) {
      have_start = false;
      break;
    }
    start[found->second] = 1.0;
    start_cost += cost[found->second];
    for (NodeIndex t : key) {
      start[static_cast<std::size_t>(z_column[static_cast<std::size_t>(t)])] = 1.0;
      start_cost += cost[static_cast<std::size_t>(z_column[static_cast<std::size_t>(t)])];
    }
  }

  CbcModel model(lp);
  model.setLogLevel(0);
  model.messageHandler()->setLogLevel(0);
  model.solver()->messageHandler()->setLogLevel(0);
  if (have_start) model.setBestSolution(start.data(), columns, start_cost, true);
  model.setNumberThreads(0);
  model.setMaximumNodes(max_nodes);
  // No strong branching: its trial LPs are what made a recombination with m = 7 on ch150 cost
  // 10 s even at 20 nodes; pseudo-costs from the start keep a node at one LP.
  model.setNumberStrong(0);
  model.setNumberBeforeTrust(0);
  limit_cbc_time(model, deadline);
  auto* clp = dynamic_cast<OsiClpSolverInterface*>(model.solver());
  if (clp != nullptr) {
    solve_lp_within(*clp, deadline, [&model] { model.initialSolve(); });
  } else {
    model.initialSolve();
  }
  if (deadline.expired()) return std::nullopt;
  CbcDeadlineHandler handler(&deadline);
  model.passInEventHandler(&handler);
  const TreeLpWatch watch(model, deadline);  // the routes CBC picks are checked below either way
  model.branchAndBound();
  const double* chosen = model.bestSolution();
  if (chosen == nullptr) return std::nullopt;

  // The chosen routes; a target served twice stays where removing it would save the least.
  std::vector<std::vector<NodeIndex>> picked;
  for (std::size_t r = 0; r < routes_.size(); ++r) {
    if (chosen[r] > 0.5) picked.push_back(routes_[r].targets);
  }
  // The detour through the target, even for a route's only target (unlike Plan::removal_gain,
  // which counts the whole round trip there): the rule the recombination has always kept.
  const auto removal_gain = [&](const std::vector<NodeIndex>& route, std::size_t k) {
    const NodeIndex before = k == 0 ? Instance::start_depot() : route[k - 1];
    const NodeIndex after = k + 1 == route.size() ? instance.end_depot() : route[k + 1];
    return routes::detour(instance, before, route[k], after);
  };
  for (NodeIndex t = instance.first_target(); t <= instance.last_target(); ++t) {
    std::vector<std::pair<std::size_t, std::size_t>> places;  // (route, position)
    for (std::size_t r = 0; r < picked.size(); ++r) {
      const auto at = std::find(picked[r].begin(), picked[r].end(), t);
      if (at != picked[r].end()) places.emplace_back(r, static_cast<std::size_t>(at - picked[r].begin()));
    }
    if (places.size() < 2) continue;
    std::size_t keep = 0;
    for (std::size_t k = 1; k < places.size(); ++k) {
      if (removal_gain(picked[places[k].first], places[k].second) <
          removal_gain(picked[places[keep].first], places[keep].second)) {
        keep = k;
      }
    }
    for (std::size_t k = 0; k < places.size(); ++k) {
      if (k == keep) continue;
      auto& route = picked[places[k].first];
      route.erase(route.begin() + static_cast<std::ptrdiff_t>(places[k].second));
    }
  }
  Solution solution;
  for (auto& targets : picked) {
    if (targets.empty()) continue;
    if (!fits_range(routes::path_length(instance, targets), instance.flight_range())) return std::nullopt;
    Route route;
    route.targets = std::move(targets);
    solution.routes.push_back(std::move(route));
  }
  return Plan::from_solution(instance, solution);
}

}  // namespace uavcover::mmas_ls
