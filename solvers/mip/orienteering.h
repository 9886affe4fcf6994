#pragma once
// One UAV on a symmetric closed-tour instance is an Orienteering Problem, and its edge model is
// far smaller than the arc model (one column per edge, no flow columns, ~K + 2 rows on full ch150
// against ~39 000) while its length budget Σ d_e x_e ≤ FR is exact: the "one budget for m routes"
// weakness of the arc model does not arise with one route. Branch-and-cut in the style of
// Fischetti, Salazar-González and Toth (1998), docs/mip.md ("The orienteering model"):
//
//   max Σ p_i y_i   s.t.  x(δ(i)) = 2 y_i (targets),  x(δ(0)) ≤ 2,  Σ d_e x_e ≤ FR⁺,
//                         x_{0i} ∈ {0,1,2}, x_{ij} ∈ {0,1}, y ∈ {0,1},
//
// with the cuts of OrienteeringCutGenerator: generalised subtour elimination x(δ(S)) ≥ 2 y_i,
// logical x_e ≤ y_i, conflict cliques Σ_C y ≤ 1, and at candidate solutions the exact route
// length (an infeasible-route cut when it does not fit, possible only within LP tolerances).
#include <functional>
#include <limits>
#include <memory>
#include <vector>

#include <CglCutGenerator.hpp>
#include <OsiClpSolverInterface.hpp>
#include <nlohmann/json.hpp>

#include "models/instance.h"
#include "solvers/deadline.h"
#include "solvers/lp_deadline.h"
#include "solvers/mip/arc_phase.h"
#include "solvers/mip/top_formulation.h"

namespace uavcover::mip {

// An edge of the model: node 0 is the base (both depots), 1..K the formulation's targets.
struct Edge {
  int first = 0;   // the smaller end (0 for depot edges)
  int second = 0;  // a target
  Distance length = 0.0;
};

struct OrienteeringModel {
  const TopFormulation* formulation = nullptr;
  std::vector<Edge> edges;                  // the depot edges first (edge t - 1 is {0, t}), then targets
  std::vector<std::vector<int>> edges_at;  // per node 0..K, incident edges
  int x_column(int edge) const { return edge; }
  int y_column(int target) const { return static_cast<int>(edges.size()) + target - 1; }
  int num_columns() const { return static_cast<int>(edges.size()) + formulation->num_targets(); }
};

// The edge model holds every route of the instance: closed tours on distances symmetric among the
// base and the reachable targets (d(s,t) = d(t,e) too).
bool symmetric_closed_tours(const TopFormulation& f, const Instance& instance);
// The edge model is exact: symmetric closed tours and one UAV.
bool orienteering_model_applies(const TopFormulation& f, const Instance& instance);
// Edges from the formulation's arcs (an edge wherever an arc runs either way).
OrienteeringModel build_orienteering_model(const TopFormulation& f);

struct OrienteeringCounters {
  long long subtour = 0;     // x(δ(S)) >= 2 y_i
  long long logical = 0;     // x_e <= y_i
  long long clique = 0;      // conflict cliques
  long long infeasible_route = 0;
  long long calls = 0;
  long long rejected_incumbents = 0;
};

// The cuts an integral point violates (a cycle away from the base, a route that does not fit);
// returns how many. 0: the point is one feasible route (or none).
int separate_orienteering_candidate(const OrienteeringModel& model, const Instance& instance, const double* values,
                                    OsiCuts& cuts, OrienteeringCounters& counters);
// The cuts a fractional point violates by more than a small margin (all globally valid).
void separate_orienteering_fractional(const OrienteeringModel& model, const double* values, OsiCuts& cuts,
                                      OrienteeringCounters& counters);

class OrienteeringCutGenerator final : public CglCutGenerator {
 public:
  OrienteeringCutGenerator(const OrienteeringModel* model, const Instance* instance, const Deadline* deadline,
                           std::shared_ptr<OrienteeringCounters> counters);
  CglCutGenerator* clone() const override;
  void generateCuts(const OsiSolverInterface& solver, OsiCuts& cuts, const CglTreeInfo info = CglTreeInfo()) override;

 private:
  const OrienteeringModel* model_;
  const Instance* instance_;
  const Deadline* deadline_;
  std::shared_ptr<OrienteeringCounters> counters_;
};

// The LP of the model with the objective of phase 1 (−score: CBC minimises).
OsiClpSolverInterface build_orienteering_lp(const OrienteeringModel& model);
// Column values of one local route (empty: no route); false when an edge is missing.
bool encode_orienteering_route(const OrienteeringModel& model, const std::vector<int>& route, std::vector<double>& values);
// The route along the edges set at an integral point (local targets; empty when none leaves the base).
std::vector<int> decode_orienteering_route(const OrienteeringModel& model, const double* values);

// The root's cut loop, run before CBC: solves `lp`, adds the cuts its solution violates as rows,
// and again, until none is violated, the LP value stalls (less than 1e-6 in 10 passes), 300 passes
// or the deadline. Every row added is globally valid, so the last LP value solved to optimality
// bounds the minimised objective from below (NaN when none was); CBC then starts from the rows.
// `extra`, when given, adds globally valid cuts of its own at every pass, after the orienteering
// cuts (the fleet edge bound's route budget cuts).
struct RootCuts {
  double plain = std::numeric_limits<double>::quiet_NaN();  // the first pass: the plain LP relaxation
  double bound = std::numeric_limits<double>::quiet_NaN();
  int passes = 0;
  int rows_added = 0;
};
using ExtraSeparator = std::function<void(const double* values, OsiCuts& cuts)>;
RootCuts run_root_cut_loop(OsiClpSolverInterface& lp, const OrienteeringModel& model, const Instance& instance,
                           const Deadline& deadline, OrienteeringCounters& counters,
                           const ExtraSeparator& extra = {});

struct OrienteeringPhaseSetup {
  const OrienteeringModel* model = nullptr;
  const Instance* instance = nullptr;
  const Deadline* deadline = nullptr;
  bool log = false;
  std::shared_ptr<OrienteeringCounters> counters;
  const std::vector<double>* start = nullptr;
  double start_objective = 0.0;
  double cutoff_increment = 0.0;
  CbcDeadlineHandler::Report report;
};

// One CBC run over `lp` (objective set), solved again with the cuts its final incumbent violates
// until that incumbent is one feasible route, as solve_phase does for the arc model.
PhaseOutcome solve_orienteering_phase(OsiClpSolverInterface lp, const OrienteeringPhaseSetup& setup);

}  // namespace uavcover::mip
