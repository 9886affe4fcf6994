#pragma once
// The MIP's own cut generator, called by CBC at fractional LP points and at every candidate
// solution. All its cuts are globally valid.
//  - connectivity: for a set S of targets and a target i in S, x(δ⁻(S)) >= y_i (a visited target
//    is reached from the start depot); separated by max-flow / min-cut on the LP support;
//  - incompatibility: at most m targets of a clique of the conflict graph are visited (no route
//    can hold two of them); separated by greedy cliques;
//  - at candidate solutions it also checks each route's exact length: a route longer than the
//    range (possible only within LP tolerances) is forbidden by x(path) <= |path| - 1, and runs
//    the connectivity check whatever the options, which rules out cycles too short for the
//    distance flow to see (near-coincident targets).
// CBC does not pass every incumbent through the generator (strong branching and heuristics can
// bypass it), so the solver also checks the final incumbent with separate_candidate() and
// re-solves with the violated cuts added when it fails.
#include <algorithm>
#include <functional>
#include <memory>
#include <vector>

#include <CglCutGenerator.hpp>

#include "models/instance.h"
#include "solvers/deadline.h"
#include "solvers/mip/top_formulation.h"

namespace uavcover::mip {

// Cuts added, per family (shared by CBC's clones of the generator).
struct CutCounters {
  long long connectivity = 0;
  long long incompatibility = 0;
  long long infeasible_path = 0;
  long long calls = 0;
  long long rejected_incumbents = 0;  // final CBC incumbents that failed the candidate check
};

struct CutOptions {
  bool connectivity = true;     // at fractional points (always checked at solutions)
  bool incompatibility = true;  // at fractional points
};

// Appends the cuts an integral point violates: connectivity for cycles not reached from the start
// depot, and path cuts for routes that do not fit the range. Returns how many; 0 means the point is
// a set of feasible routes.
int separate_candidate(const TopFormulation& formulation, const Instance& instance,
                       const double* values, OsiCuts& cuts, CutCounters& counters);

// Shared with the orienteering model's generator (orienteering.h):
// Inserts a globally valid cut unless `cuts` already holds the same one; returns whether it was new.
bool insert_cut(OsiCuts& cuts, std::vector<int>& columns, std::vector<double>& coefficients,
                double lower, double upper);
// Greedy cliques of the conflict graph violated at `values` (at most m of a clique are visited),
// lifted with targets at zero; `y_column` maps a local target to its column. Counts into `added`.
void separate_conflict_cliques(const TopFormulation& f, const double* values,
                               const std::function<int(int)>& y_column, OsiCuts& cuts, long long& added);

// Pushes as much as the residual capacities allow, at most `limit`, along the path a search from
// the base (node 0) recorded in `parent` up to `sink`; `at(from, to)` indexes `residual`. Returns
// the amount pushed (the augmenting step of both models' max-flow separations).
template <class At>
double augment_from_base(std::vector<double>& residual, const std::vector<int>& parent, int sink, double limit, At at) {
  double bottleneck = limit;
  for (int v = sink; v != 0; v = parent[static_cast<std::size_t>(v)]) {
    bottleneck = std::min(bottleneck, residual[at(parent[static_cast<std::size_t>(v)], v)]);
  }
  for (int v = sink; v != 0; v = parent[static_cast<std::size_t>(v)]) {
    residual[at(parent[static_cast<std::size_t>(v)], v)] -= bottleneck;
    residual[at(v, parent[static_cast<std::size_t>(v)])] += bottleneck;
  }
  return bottleneck;
}

class TopCutGenerator final : public CglCutGenerator {
 public:
  // Everything pointed to must outlive the generator and its clones.
  TopCutGenerator(const TopFormulation* formulation, const Instance* instance, CutOptions options,
                  const Deadline* deadline, std::shared_ptr<CutCounters> counters);

  CglCutGenerator* clone() const override;
  void generateCuts(const OsiSolverInterface& solver, OsiCuts& cuts,
                    const CglTreeInfo info = CglTreeInfo()) override;

 private:
  const TopFormulation* formulation_;
  const Instance* instance_;
  CutOptions options_;
  const Deadline* deadline_;
  std::shared_ptr<CutCounters> counters_;
};

}  // namespace uavcover::mip
