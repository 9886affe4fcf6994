#pragma once
// mmas-ls: MAX-MIN Ant System with local search, plus iterated local search chains (ruin and
// recreate, record-to-record acceptance), for the Team Orienteering Problem. See docs/mmas-ls.md.
#include <memory>

#include "solvers/mmas_ls/mmas_ls_params.h"
#include "solvers/solver.h"

namespace uavcover {

// Throws std::invalid_argument when a parameter is out of range.
std::unique_ptr<Solver> make_mmas_ls_solver(const MmasLsParams& params);

// The stall limit used when params.stall_iterations is 0, for an instance with this many
// reachable targets and UAVs: max(300, 6n), and max(300, 9n) with 2 UAVs.
int default_stall_iterations(int reachable_targets, int uavs);
// The restart limit (pheromone reset, chain restart) used when restart_after and
// stall_iterations are both 0: a quarter of the 6n stall, for any fleet.
int default_restart_iterations(int reachable_targets);
// The stall limit of each nested decomposition run when params.decomposition_stall is 0, for a
// subproblem with this many reachable targets: max(100, 3n / 2), rounded down.
int default_decomposition_stall(int reachable_targets);

}  // namespace uavcover
