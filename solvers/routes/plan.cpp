#include "solvers/routes/plan.h"

#include <algorithm>
#include <cassert>

namespace uavcover::routes {

Distance path_length(const Instance& instance, const std::vector<NodeIndex>& targets) {
  if (targets.empty()) return 0.0;
  Distance length = instance.distance(Instance::start_depot(), targets.front());
  for (std::size_t k = 1; k < targets.size(); ++k) length += instance.distance(targets[k - 1], targets[k]);
  return length + instance.distance(targets.back(), instance.end_depot());
}

Plan::Plan(const Instance& instance)
    : instance_(&instance),
      end_(instance.end_depot()),
      routes_(static_cast<std::size_t>(instance.uavs())),
      lengths_(static_cast<std::size_t>(instance.uavs()), 0.0),
      versions_(static_cast<std::size_t>(instance.uavs()), 0),
      shortened_(static_cast<std::size_t>(instance.uavs())),
      prefixes_(static_cast<std::size_t>(instance.uavs())),
      route_of_(static_cast<std::size_t>(instance.num_nodes()), -1),
      position_of_(static_cast<std::size_t>(instance.num_nodes()), -1),
      unrouted_slot_(static_cast<std::size_t>(instance.num_nodes()), -1),
      reachable_(instance.reachable_targets()) {
  unrouted_.reserve(reachable_.size());
  for (NodeIndex node : reachable_) mark_unrouted(node);
}

Plan Plan::from_solution(const Instance& instance, const Solution& solution) {
  Plan plan(instance);
  int r = 0;
  for (const Route& route : solution.routes) {
    if (route.targets.empty()) continue;
    assert(r < plan.num_routes());
    plan.assign(r++, route.targets);
  }
  return plan;
}

Solution Plan::to_solution() const {
  Solution solution;
  for (const auto& targets : routes_) {
    if (!targets.empty()) solution.routes.push_back(Route{targets});
  }
  return solution;
}

Distance Plan::total_distance() const {
  Distance total = 0.0;
  for (Distance length : lengths_) total += length;
  return total;
}

int Plan::covered() const {
  int count = 0;
  for (const auto& targets : routes_) count += static_cast<int>(targets.size());
  return count;
}

void Plan::mark_unrouted(NodeIndex node) {
  const auto k = static_cast<std::size_t>(node);
  route_of_[k] = -1;
  position_of_[k] = -1;
  if (unrouted_slot_[k] >= 0) return;
  // Targets outside the reachable set never re-enter the unrouted list: no route could take them.
  if (!fits_range(instance_->round_trip(node), instance_->flight_range())) return;
  unrouted_slot_[k] = static_cast<int>(unrouted_.size());
  unrouted_.push_back(node);
}

void Plan::mark_routed(NodeIndex node, int r) {
  const auto k = static_cast<std::size_t>(node);
  route_of_[k] = r;
  const int slot = unrouted_slot_[k];
  if (slot < 0) return;
  const NodeIndex moved = unrouted_.back();
  unrouted_[static_cast<std::size_t>(slot)] = moved;
  unrouted_slot_[static_cast<std::size_t>(moved)] = slot;
  unrouted_.pop_back();
  unrouted_slot_[k] = -1;
}

void Plan::refresh(int r) {
  const auto& targets = routes_[static_cast<std::size_t>(r)];
  ++versions_[static_cast<std::size_t>(r)];
  auto& prefix = prefixes_[static_cast<std::size_t>(r)];
  prefix.resize(targets.size());
  Distance flown = 0.0;
  NodeIndex previous = Instance::start_depot();
  for (std::size_t k = 0; k < targets.size(); ++k) {
    position_of_[static_cast<std::size_t>(targets[k])] = static_cast<int>(k);
    flown += d(previous, targets[k]);
    prefix[k] = flown;
    previous = targets[k];
  }
  lengths_[static_cast<std::size_t>(r)] = targets.empty() ? 0.0 : flown + d(previous, end_);
}

void Plan::insert(int r, int gap, NodeIndex node) {
  assert(!is_routed(node));
  auto& targets = routes_[static_cast<std::size_t>(r)];
  targets.insert(targets.begin() + gap, node);
  mark_routed(node, r);
  score_ += instance_->score(node);
  refresh(r);
}

void Plan::erase(int r, int index) {
  auto& targets = routes_[static_cast<std::size_t>(r)];
  const NodeIndex node = targets[static_cast<std::size_t>(index)];
  targets.erase(targets.begin() + index);
  mark_unrouted(node);
  score_ -= instance_->score(node);
  refresh(r);
}

void Plan::reverse(int r, int first, int last) {
  auto& targets = routes_[static_cast<std::size_t>(r)];
  std::reverse(targets.begin() + first, targets.begin() + last + 1);
  refresh(r);
}

void Plan::assign(int r, std::vector<NodeIndex> targets) {
  auto& current = routes_[static_cast<std::size_t>(r)];
  for (NodeIndex node : current) {
    mark_unrouted(node);
    score_ -= instance_->score(node);
  }
  for (NodeIndex node : targets) {
    assert(!is_routed(node));
    mark_routed(node, r);
    score_ += instance_->score(node);
  }
  current = std::move(targets);
  refresh(r);
}

void Plan::assign(int r1, std::vector<NodeIndex> targets1, int r2, std::vector<NodeIndex> targets2) {
  assert(r1 != r2);
  // Clear both first: the new routes may swap targets between them.
  for (int r : {r1, r2}) {
    for (NodeIndex node : routes_[static_cast<std::size_t>(r)]) {
      mark_unrouted(node);
      score_ -= instance_->score(node);
    }
    routes_[static_cast<std::size_t>(r)].clear();
  }
  assign(r1, std::move(targets1));
  assign(r2, std::move(targets2));
}

}  // namespace uavcover::routes
