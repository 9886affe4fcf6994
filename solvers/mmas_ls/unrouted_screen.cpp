#include "solvers/mmas_ls/unrouted_screen.h"

#include <algorithm>

namespace uavcover::mmas_ls {

UnroutedScreen::UnroutedScreen(const routes::Plan& plan, const NearestTargetLists* neighbours)
    : plan_(&plan),
      neighbours_(neighbours),
      stamps_(static_cast<std::size_t>(plan.num_routes()), 0),
      near_(static_cast<std::size_t>(plan.num_routes())) {}

const std::vector<NodeIndex>& UnroutedScreen::for_route(int r) {
  const routes::Plan& plan = *plan_;
  if (neighbours_ == nullptr || plan.route_size(r) == 0) return plan.unrouted();
  const auto k = static_cast<std::size_t>(r);
  if (stamps_[k] == plan.version(r) + 1) return near_[k];
  const Instance& instance = plan.instance();
  std::vector<NodeIndex>& near = near_[k];
  near.clear();
  const auto collect = [&](NodeIndex node) {
    for (NodeIndex u : (*neighbours_)[static_cast<std::size_t>(node)]) {
      // The plan's unrouted list holds only targets whose round trip fits; keep to the same set.
      if (!plan.is_routed(u) && fits_range(instance.round_trip(u), instance.flight_range())) near.push_back(u);
    }
  };
  collect(Instance::start_depot());
  collect(instance.end_depot());
  for (NodeIndex node : plan.route(r)) collect(node);
  std::sort(near.begin(), near.end());
  near.erase(std::unique(near.begin(), near.end()), near.end());
  stamps_[k] = plan.version(r) + 1;
  return near;
}

bool UnroutedScreen::tries(int r, NodeIndex u) {
  if (neighbours_ == nullptr || plan_->route_size(r) == 0) return true;
  const auto& near = for_route(r);
  return std::binary_search(near.begin(), near.end(), u);
}

routes::Insertion UnroutedScreen::insertion(int r, NodeIndex u) const {
  const routes::Plan& plan = *plan_;
  if (neighbours_ == nullptr || plan.route_size(r) == 0) return plan.cheapest_insertion(r, u);
  routes::Insertion best;
  const auto try_gap = [&](int gap) {
    const Distance cost = plan.insertion_cost(r, gap, u);
    if (cost < best.cost || (cost == best.cost && gap < best.gap)) best = {gap, cost};
  };
  try_gap(0);
  try_gap(plan.route_size(r));
  for (NodeIndex v : (*neighbours_)[static_cast<std::size_t>(u)]) {
    if (plan.route_of(v) != r) continue;
    try_gap(plan.position_of(v));
    try_gap(plan.position_of(v) + 1);
  }
  return best;
}

std::vector<NodeIndex> UnroutedScreen::on_some_route() {
  const routes::Plan& plan = *plan_;
  if (neighbours_ == nullptr) return plan.unrouted();
  std::vector<NodeIndex> all;
  for (int r = 0; r < plan.num_routes(); ++r) {
    if (plan.route_size(r) == 0) {
      all = plan.unrouted();
      break;
    }
    for (NodeIndex u : for_route(r)) {
      if (!plan.is_routed(u)) all.push_back(u);
    }
  }
  std::sort(all.begin(), all.end());
  all.erase(std::unique(all.begin(), all.end()), all.end());
  return all;
}

}  // namespace uavcover::mmas_ls
