#include "solvers/nn/nn_solver.h"

#include <limits>
#include <stdexcept>
#include <vector>

namespace uavcover {

std::string to_string(NnRule rule) { return param::choice_name(&NnParams::rule, rule); }
NnRule parse_nn_rule(std::string_view text) { return param::parse_choice(&NnParams::rule, text); }
std::vector<std::string> nn_rule_names() { return param::choice_names(&NnParams::rule); }

Solution nearest_neighbour_routes(const Instance& instance, NnRule rule, const NeighbourLists* neighbours) {
  const bool literal = rule == NnRule::nearest_then_home;
  const NodeIndex end = instance.end_depot();
  std::vector<char> visited(static_cast<std::size_t>(instance.num_nodes()), 0);
  Solution solution;
  for (int uav = 0; uav < instance.uavs(); ++uav) {
    Route route;
    NodeIndex current = Instance::start_depot();
    Distance flown = 0.0;
    // The UAV may fly to j: not visited, and (nearest-reachable) home is still within range after.
    const auto acceptable = [&](NodeIndex j, Distance step) {
      return !visited[static_cast<std::size_t>(j)] &&
             (literal || fits_range(flown + step + instance.distance(j, end), instance.flight_range()));
    };
    while (true) {
      NodeIndex nearest = -1;
      Distance nearest_distance = std::numeric_limits<Distance>::infinity();
      if (neighbours != nullptr) {
        // The list is ordered as the full scan ranks targets, so its first acceptable target is the
        // scan's answer.
        for (const NodeIndex j : neighbours->of(current)) {
          const Distance step = instance.distance(current, j);
          if (acceptable(j, step)) {
            nearest = j;
            nearest_distance = step;
            break;
          }
        }
      }
      if (nearest < 0) {
        for (NodeIndex j = instance.first_target(); j <= instance.last_target(); ++j) {
          if (visited[static_cast<std::size_t>(j)]) continue;
          const Distance step = instance.distance(current, j);
          // Strict '<' keeps the lower index on ties.
          if (step < nearest_distance && acceptable(j, step)) {
            nearest = j;
            nearest_distance = step;
          }
        }
      }
      if (nearest < 0) break;
      // Read literally, the UAV goes home when the nearest target does not leave it enough range.
      if (literal && !fits_range(flown + nearest_distance + instance.distance(nearest, end), instance.flight_range()))
        break;
      visited[static_cast<std::size_t>(nearest)] = 1;
      route.targets.push_back(nearest);
      flown += nearest_distance;
      current = nearest;
    }
    if (route.targets.empty()) break;  // nothing is left that any later UAV could reach either
    solution.routes.push_back(std::move(route));
  }
  return solution;
}

Solution nearest_neighbour_routes(const Instance& instance, NnRule rule) {
  if (instance.num_targets() > kNnListTargets && NeighbourLists::applies(instance)) {
    const NeighbourLists neighbours(instance, kNnListLength);
    return nearest_neighbour_routes(instance, rule, &neighbours);
  }
  return nearest_neighbour_routes(instance, rule, nullptr);
}

namespace {

class NnSolver final : public Solver {
 public:
  explicit NnSolver(NnParams params) : params_(params) {}
  std::string name() const override { return "nn"; }
  nlohmann::json parameters() const override { return params_.to_json(); }
  SolveResult solve(const Instance& instance, SolveContext& context) override {
    SolveResult result;
    result.solution = nearest_neighbour_routes(instance, params_.rule);
    result.stats.iterations = 1;
    result.stats.time_s = context.deadline.elapsed_s();
    return result;
  }

 private:
  NnParams params_;
};

}  // namespace

std::unique_ptr<Solver> make_nn_solver(const NnParams& params) {
  params.validate();
  return std::make_unique<NnSolver>(params);
}

}  // namespace uavcover
