#include "solvers/mmas_ls/ruin_recreate.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace uavcover::mmas_ls {

namespace {
// Taking targets out of a route lengthens it when the matrix breaks the triangle inequality; a
// route that no longer fits is emptied (never happens on metric instances).
void drop_overlong_routes(Plan& plan) {
  for (int r = 0; r < plan.num_routes(); ++r) {
    if (!plan.fits(plan.length(r))) plan.clear_route(r);
  }
}
}  // namespace

void ruin(Plan& plan, double max_fraction, Rng& rng, int max_targets) {
  const int served = plan.covered();
  if (served == 0) return;
  const int most =
      std::min(max_targets, std::max(1, static_cast<int>(std::lround(max_fraction * served))));
  const int count = 1 + static_cast<int>(rng.below(static_cast<std::uint64_t>(most)));
  std::vector<NodeIndex> routed;
  routed.reserve(static_cast<std::size_t>(served));
  for (int r = 0; r < plan.num_routes(); ++r) {
    routed.insert(routed.end(), plan.route(r).begin(), plan.route(r).end());
  }
  std::sort(routed.begin(), routed.end());  // independent of the route order
  const NodeIndex centre = routed[rng.below(routed.size())];
  auto kind = rng.below(4);
  // A string of the route instead of all of it: when it is longer than max_targets, and with one
  // UAV, where clearing the route empties the plan (a restart from nothing that the chain's
  // acceptance then almost never keeps; #16: ch150 FR = 2CD, 1 UAV, reaches its best sooner).
  if (kind == 0 && (plan.num_routes() == 1 || plan.route_size(plan.route_of(centre)) > max_targets)) kind = 1;
  switch (kind) {
    case 0: {  // one whole route
      plan.clear_route(plan.route_of(centre));
      return;
    }
    case 1: {  // a string of consecutive targets around the centre
      const int r = plan.route_of(centre);
      const int length = std::min(count, plan.route_size(r));
      const int latest_start = std::min(plan.position_of(centre), plan.route_size(r) - length);
      const int earliest_start = std::max(0, plan.position_of(centre) - length + 1);
      const int first =
          earliest_start +
          static_cast<int>(rng.below(static_cast<std::uint64_t>(latest_start - earliest_start + 1)));
      for (int k = 0; k < length; ++k) plan.erase(r, first);
      drop_overlong_routes(plan);
      return;
    }
    case 2: {  // random targets anywhere
      for (std::size_t k = routed.size(); k > 1; --k) std::swap(routed[k - 1], routed[rng.below(k)]);
      break;
    }
    default: {  // the centre and the served targets nearest to it
      std::sort(routed.begin(), routed.end(), [&](NodeIndex a, NodeIndex b) {
        const Distance da = plan.d(centre, a);
        const Distance db = plan.d(centre, b);
        return da != db ? da < db : a < b;
      });
      break;
    }
  }
  routed.resize(static_cast<std::size_t>(count));
  for (NodeIndex node : routed) plan.erase(plan.route_of(node), plan.position_of(node));
  drop_overlong_routes(plan);
}

void recreate_randomly(Plan& plan, Rng& rng) {
  UnroutedScreen every_target(plan, nullptr);
  recreate_randomly(plan, rng, every_target);
}

void recreate_randomly(Plan& plan, Rng& rng, UnroutedScreen& screen, const Deadline* deadline) {
  std::vector<NodeIndex> order = screen.on_some_route();
  std::sort(order.begin(), order.end());
  std::erase_if(order, [&](NodeIndex u) { return plan.instance().score(u) <= 0; });
  // The cheapest feasible gap over all routes (the first of equally cheap ones); 0 when none fits.
  const auto cheapest = [&](NodeIndex u, int& best_route, int& best_gap) {
    best_route = -1;
    best_gap = -1;
    Distance best_cost = 0.0;
    for (int r = 0; r < plan.num_routes(); ++r) {
      if (!screen.tries(r, u)) continue;
      const routes::Insertion insertion = screen.insertion(r, u);
      if ((best_route < 0 || insertion.cost < best_cost) && plan.fits(plan.length(r) + insertion.cost)) {
        best_route = r;
        best_gap = insertion.gap;
        best_cost = insertion.cost;
      }
    }
    return best_cost;
  };
  // The insertion order: random, or by score or by score per extra length, each with noise.
  const auto mode = rng.below(3);
  if (mode == 0) {
    for (std::size_t k = order.size(); k > 1; --k) std::swap(order[k - 1], order[rng.below(k)]);
  } else {
    std::vector<std::pair<double, NodeIndex>> keyed;
    for (NodeIndex u : order) {
      int route = -1;
      int gap = -1;
      const double cost = std::max(cheapest(u, route, gap), 1e-9);
      const double score = static_cast<double>(plan.instance().score(u));
      const double noise = 0.75 + 0.5 * rng.uniform();
      keyed.emplace_back(-(mode == 1 ? score : score / cost) * noise, u);
    }
    std::sort(keyed.begin(), keyed.end());
    for (std::size_t k = 0; k < keyed.size(); ++k) order[k] = keyed[k].second;
  }
  for (NodeIndex u : order) {
    if (deadline != nullptr && deadline->expired()) return;
    int route = -1;
    int gap = -1;
    cheapest(u, route, gap);
    if (route >= 0) plan.insert(route, gap, u);
  }
}

}  // namespace uavcover::mmas_ls
