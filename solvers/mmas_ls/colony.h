#pragma once
// The MAX-MIN Ant System part (Stützle & Hoos 2000): pheromone on the arcs between nodes, kept in
// [tau_min, tau_max]; tau_max follows the best solution's quality and the evaporation rate, tau_min
// follows p_best. Ants build m routes one after another, each step drawn from the nearest
// candidates of the current node in proportion to tau^alpha * eta^beta, with the score-aware
// heuristic eta_ij = score_j^gamma / d_ij; a UAV only flies to targets from which it can still reach
// the end depot.
#include <vector>

#include "models/instance.h"
#include "models/random.h"
#include "solvers/deadline.h"
#include "solvers/mmas_ls/mmas_ls_params.h"
#include "solvers/routes/plan.h"

namespace uavcover::mmas_ls {

using routes::Plan;

class Colony {
 public:
  // O(n²) powers (10 s under load on 3 000 nodes): with a `deadline` (may be null) it stops
  // building once that has expired, and must then not be used (the caller's own check stops it).
  // On large instances (large_instance.h) the tables hold only each node's candidate arcs, from the
  // k-d tree's neighbour lists: O(n · candidates) time and memory.
  Colony(const Instance& instance, const MmasLsParams& params, const Deadline* deadline = nullptr);
  // About the bytes the tables take, before building them (for the working-memory check).
  static double table_bytes(const Instance& instance, const MmasLsParams& params);

  // Sets tau_max and tau_min from the best solution's score and resets every arc to tau_max.
  void reset(Score best_score);
  // Evaporates every arc, deposits on the arcs of `plan` (quality score / upper bound) and clamps
  // to [tau_min, tau_max] updated for `best_score`.
  void update(const Plan& plan, Score best_score);
  // Caches tau^alpha * eta^beta; call after reset/update, before constructing.
  void prepare();

  // One ant's routes (feasible; no local search yet). Cut short once the colony's deadline expires.
  Plan construct(Rng& rng) const;

  double tau_min() const { return tau_min_; }
  double tau_max() const { return tau_max_; }
  double tau(NodeIndex from, NodeIndex to) const;
  // Whether the tables hold only the candidate arcs (large instances).
  bool sparse() const { return sparse_; }

 private:
  std::size_t index(NodeIndex from, NodeIndex to) const {
    return static_cast<std::size_t>(from) * static_cast<std::size_t>(nodes_) + static_cast<std::size_t>(to);
  }
  static constexpr std::size_t kNoSlot = ~std::size_t{0};
  // The arc's entry in the tables; in sparse mode kNoSlot for an arc that is not a candidate.
  std::size_t slot(NodeIndex from, NodeIndex to) const;
  void build_candidate_tables(const Deadline* deadline);  // sparse mode
  double eta_power(NodeIndex from, NodeIndex to) const;
  void set_limits(Score best_score);
  double quality(Score score) const;

  const Instance* instance_;
  MmasLsParams params_;
  const Deadline* deadline_;       // may be null
  int nodes_;
  bool sparse_;                    // tables per candidate slot (node * candidates + slot), not per arc
  double score_bound_;             // sum of reachable scores; qualities are relative to it
  std::vector<double> eta_power_;  // eta^beta per arc
  std::vector<double> tau_;
  double tau_off_ = 1.0;           // sparse mode: every arc off the tables (evaporates, never deposited)
  std::vector<double> weight_;                      // tau^alpha * eta^beta per arc
  std::vector<std::vector<NodeIndex>> candidates_;  // per node: best targets by eta
  double tau_min_ = 0.0;
  double tau_max_ = 1.0;
};

// Throws std::invalid_argument, before anything is allocated, when the colony's tables for
// `instance` would exceed the working-memory limit (dense n x n tables on a large instance without
// coordinates).
void check_colony_memory(const Instance& instance, const MmasLsParams& params);

}  // namespace uavcover::mmas_ls
