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
  // Steps at which no candidate arc fitted and the ant took the nearest feasible target (only on
  // candidate-restricted colonies; always 0 on the paper's full scan).
  long long fallback_steps = 0;

  Objective objective() const { return {score, distance}; }
  int num_routes() const { return static_cast<int>(route_ends.size()); }
  void clear();
  Solution to_solution() const;
};

// Working memory for construction; one per thread.
struct AntScratch {
  std::vector<NodeIndex> candidates;  // targets the current UAV may still fly to
  std::vector<char> visited;          // per node
  std::vector<NodeIndex> row_choices;  // candidate-restricted: the current row's arcs that fit
};

// The paper's full scan (every unvisited target is a candidate at every step, five n x n tables)
// up to this many targets; above it trails and weights live only on candidate arcs. The five
// tables cost 40 n^2 bytes (1 GB at 5 000 targets) and every step scans all n targets, so the
// paper's algorithm stays exact on every instance where that is affordable: ch150, the Chao sets,
// the subsamples, and every TSPLIB file scripts/get-data fetches by default (at most 5 000 nodes).
inline constexpr int kMmasFullScanMaxTargets = 5000;
// Candidate arcs per node above the switch: the nearest targets an ant may visit, among the
// kMmasCandidateArcs nearest targets (solvers/neighbour_lists.h). The start depot's row holds every
// target an ant may visit, so each UAV's first step is Eq. 1 over all of them.
inline constexpr int kMmasCandidateArcs = 20;
// True when the colony for `instance` keeps trails only on candidate arcs.
bool mmas_candidate_restricted(const Instance& instance);

// The distances, the detours d_ij + d_j,end, eta^beta, the trails and the weights: five n x n
// tables of doubles (the full scan).
inline constexpr int kColonyMatrices = 5;
// What the colony's tables for `instance` take, estimated before anything is allocated: five n x n
// tables on the full scan; per candidate arc a head, its distance, detour, eta^beta, trail and
// weight (44 bytes) plus the neighbour lists and per-node vectors above the switch.
double colony_memory_bytes(const Instance& instance);
// Throws std::invalid_argument, with what they would need and the limit, when the colony's tables
// for `instance` exceed the working-memory limit.
void check_colony_memory(const Instance& instance);

class MmasColony {
 public:
  // Keeps a reference to `instance`, which must outlive the colony. Trails start at 1. It checks
  // check_colony_memory first.
  MmasColony(const Instance& instance, const MmasParams& params);

  const Instance& instance() const { return instance_; }
  // Trails and weights only on candidate arcs (above kMmasFullScanMaxTargets targets).
  bool candidate_restricted() const { return restricted_; }
  // Arcs that carry a trail: N^2 on the full scan, the candidate arcs otherwise.
  std::size_t trail_arcs() const { return trails_.size(); }
  // Targets an ant may visit: positive score and a round trip that fits the flight range. Others
  // can never improve a solution.
  const std::vector<NodeIndex>& construction_targets() const { return construction_targets_; }

  // Cost c = 1 - score_visited / score_all (Eq. 5), raised to the floor cost_floor / score_all so
  // that 1/c stays finite when everything is covered.
  double cost(Score visited_score) const;

  // The trail on from -> to; 0 on a candidate-restricted colony for an arc that carries none.
  double trail(NodeIndex from, NodeIndex to) const;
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
  // The candidate-restricted colony: rows of candidate arcs (build_candidate_rows) and the
  // construction over them, with the fallback to the nearest feasible target.
  void build_candidate_rows();
  void construct_restricted(Rng& rng, AntScratch& scratch, AntSolution& out) const;
  // The candidate arc from -> to, or -1.
  std::ptrdiff_t arc(NodeIndex from, NodeIndex to) const;

  std::size_t index(NodeIndex from, NodeIndex to) const {
    return static_cast<std::size_t>(from) * num_nodes_ + static_cast<std::size_t>(to);
  }
  // The node whose trail an arc's head uses: in symmetric mode on closed tours the end depot is the
  // start depot's place, so a return leg strengthens the same edge as an outbound one.
  NodeIndex trail_node(NodeIndex node) const;
  void deposit_on(NodeIndex from, NodeIndex to, double amount);
  void refresh_weights();
  // eta_ij^beta of Eq. 1 for an arc of this length into `to`, scaled by the reference distance.
  void set_heuristic_reference(double smallest_positive_distance);
  double heuristic_power(Distance distance, NodeIndex to) const;

  const Instance& instance_;
  MmasParams params_;
  std::size_t num_nodes_ = 0;
  bool restricted_ = false;
  DistanceMatrix matrix_;                // the instance's distances as a table (full scan only)
  const Distance* distances_ = nullptr;  // matrix_, row-major
  std::vector<Distance> to_end_;         // d(j, end depot)
  // Full scan: the tables below are row-major N x N. Candidate-restricted: one entry per candidate
  // arc, node i's row is [row_begin_[i], row_begin_[i + 1]) and arc_head_ holds each arc's target.
  std::vector<std::size_t> row_begin_;
  std::vector<NodeIndex> arc_head_;
  std::vector<Distance> arc_distance_;   // d(i, j) per candidate arc
  std::vector<Distance> detours_;        // d(i, j) + d(j, end depot)
  std::vector<double> heuristic_power_;  // eta_ij^beta
  std::vector<double> trails_;           // tau_ij
  std::vector<double> weights_;          // tau_ij^alpha * eta_ij^beta (Eq. 1 numerator)
  std::vector<NodeIndex> construction_targets_;
  double cost_floor_ = 0.0;
  Score largest_score_ = 0;
  double reference_distance_ = 1.0;  // d_ref: the smallest positive distance (on a candidate arc)
  double zero_distance_ = 1e-3;      // what d = 0 counts as
};

}  // namespace uavcover
