#pragma once
// The MMAS building blocks: pheromone trails, the precomputed choice weights of Eq. 1, and the
// construction of one ant's solution. Kept apart from the solver loop so that the benchmark (and a
// solver that adds local search) can drive ants directly.
#include <cstddef>
#include <vector>

#include "models/instance.h"
#include "models/random.h"
#include "models/solution.h"
#include "models/types.h"
#include "solvers/mmas/mmas_params.h"

namespace uavcover {

// One ant's solution: every UAV's targets back to back, so that building it never allocates once
// the buffers have grown.
struct AntSolution {
  std::vector<NodeIndex> targets;  // every route's targets, route after route
  std::vector<int> route_ends;     // route r is targets[route_ends[r - 1], route_ends[r])
  Score score = 0;
  Distance distance = 0.0;  // total length, return legs included

  Objective objective() const { return {score, distance}; }
  int num_routes() const { return static_cast<int>(route_ends.size()); }
  void clear();
  Solution to_solution() const;
};

// Working memory for construction; one per thread.
struct AntScratch {
  std::vector<NodeIndex> candidates;  // targets the current UAV may still fly to
  std::vector<char> visited;          // per node
};

// The distances, the detours d_ij + d_j,end, eta^beta, the trails and the weights: five n x n
// tables of doubles.
inline constexpr int kColonyMatrices = 5;
// Throws std::invalid_argument, with what they would need and the limit, when the colony's tables
// for `instance` exceed the working-memory limit (at about 10 000 nodes).
void check_colony_memory(const Instance& instance);

class MmasColony {
 public:
  // Keeps a reference to `instance`, which must outlive the colony. Trails start at 1. It checks
  // check_colony_memory first.
  MmasColony(const Instance& instance, const MmasParams& params);

  const Instance& instance() const { return instance_; }
  // Targets an ant may visit: positive score and a round trip that fits the flight range. Others
  // can never improve a solution.
  const std::vector<NodeIndex>& construction_targets() const { return construction_targets_; }

  // Cost c = 1 - score_visited / score_all (Eq. 5), raised to the floor cost_floor / score_all so
  // that 1/c stays finite when everything is covered.
  double cost(Score visited_score) const;

  double trail(NodeIndex from, NodeIndex to) const { return trails_[index(from, to)]; }
  // Sets every trail to tau (tau_0 of Eq. 2) and refreshes the choice weights.
  void fill_trails(double tau);
  // Evaporates every trail (Eq. 7), adds `deposit` on each edge of `solution` (Eq. 8), clamps every
  // trail to [tau_min, tau_max], and refreshes the choice weights.
  void update_trails(const AntSolution& solution, double deposit, double tau_min, double tau_max);
  // The three steps of update_trails, for updates with several depositors (--deposit all-ants):
  // evaporate once, deposit each solution, then clamp and refresh the weights.
  void evaporate_trails();
  void deposit_on_routes(const AntSolution& solution, double deposit);
  void clamp_trails(double tau_min, double tau_max);
  // The smallest and largest trail, for checks.
  double min_trail() const;
  double max_trail() const;
  // The trails on the arcs into targets (from any node but the target itself): smallest, median,
  // 90th percentile, largest; for the trace. Sorts a copy: O(N^2 log N), so only when tracing.
  struct TrailSpread {
    double min, median, p90, max;
  };
  TrailSpread trail_spread() const;

  AntScratch make_scratch() const;
  // Builds one ant's solution with Eq. 1, drawing from `rng`. Const: many threads may construct
  // at once with their own scratch and output.
  void construct(Rng& rng, AntScratch& scratch, AntSolution& out) const;

 private:
  std::size_t index(NodeIndex from, NodeIndex to) const {
    return static_cast<std::size_t>(from) * num_nodes_ + static_cast<std::size_t>(to);
  }
  // The node whose trail an arc's head uses: in symmetric mode on closed tours the end depot is the
  // start depot's place, so a return leg strengthens the same edge as an outbound one.
  NodeIndex trail_node(NodeIndex node) const;
  void deposit_on(NodeIndex from, NodeIndex to, double amount);
  void refresh_weights();

  const Instance& instance_;
  MmasParams params_;
  std::size_t num_nodes_ = 0;
  DistanceMatrix matrix_;                // the instance's distances as a table
  const Distance* distances_ = nullptr;  // matrix_, row-major
  std::vector<Distance> to_end_;         // d(j, end depot)
  std::vector<Distance> detours_;        // d(i, j) + d(j, end depot), row-major
  std::vector<double> heuristic_power_;  // eta_ij^beta, row-major
  std::vector<double> trails_;           // tau_ij, row-major
  std::vector<double> weights_;          // tau_ij^alpha * eta_ij^beta, row-major (Eq. 1 numerator)
  std::vector<NodeIndex> construction_targets_;
  double cost_floor_ = 0.0;
};

}  // namespace uavcover
