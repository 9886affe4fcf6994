#pragma once
// The arc model of docs/mip.md and one CBC phase over it (phase 1 maximises the score, phase 2
// minimises the distance with the score fixed), with the small conversions the MIP's proof
// pipeline (mip_solver.cpp) needs between the model's columns and scores, distances and bounds.
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <vector>

#include <CoinPackedVector.hpp>
#include <OsiClpSolverInterface.hpp>
#include <nlohmann/json.hpp>

#include "models/instance.h"
#include "models/solution.h"
#include "solvers/deadline.h"
#include "solvers/lp_deadline.h"
#include "solvers/mip/mip_params.h"
#include "solvers/mip/top_cuts.h"
#include "solvers/mip/top_formulation.h"

namespace uavcover::mip {

// What one CBC run (one phase) ended with.
struct PhaseOutcome {
  bool ran = false;
  bool proven = false;   // optimal within CBC's gap settings
  bool stopped = false;  // cut short by the deadline or the stop flag
  std::vector<double> best;  // incumbent column values; empty when there is none
  double objective = std::numeric_limits<double>::infinity();   // CBC's (minimised) objective
  double bound = -std::numeric_limits<double>::infinity();      // lower bound on it
  long long nodes = 0;
  double time_s = 0.0;
  double root_lp = std::numeric_limits<double>::quiet_NaN();  // plain LP relaxation
  double root_after_cuts = std::numeric_limits<double>::quiet_NaN();
};

// The LP of docs/mip.md without an objective: columns x, y (binary) and f (continuous). Empty when
// the deadline came first (on 1 000 nodes there are a million arcs and two million flow rows).
std::optional<OsiClpSolverInterface> build_lp(const TopFormulation& f, const Deadline& deadline);

struct PhaseSetup {
  const TopFormulation* formulation = nullptr;
  const Instance* instance = nullptr;
  const MipParams* params = nullptr;
  const Deadline* deadline = nullptr;
  std::shared_ptr<CutCounters> counters;
  const std::vector<double>* start = nullptr;  // incumbent to start from, may be null
  double start_objective = 0.0;
  double cutoff_increment = 0.0;  // 0: CBC's choice (it finds the score's granularity itself)
  CbcDeadlineHandler::Report report;
};

// One phase on CBC over `lp` (with its objective set), solved again with the cuts its final
// incumbent violates until that incumbent is a set of feasible routes.
PhaseOutcome solve_phase(OsiClpSolverInterface lp, const PhaseSetup& setup);

// What one CBC phase needs whatever the model (the arc model above, the orienteering model of
// orienteering.h): `add_generators` adds the model's cut generators to CBC's model (CBC copies
// them), which must see every candidate solution; `check_candidate` appends the cuts a point
// violates (0: it is feasible), and the phase is solved again with the cuts CBC's final incumbent
// violates, at most 20 times (`count_rejected` counts each), since strong branching and heuristics
// can bypass the generators.
struct CbcPhase {
  const Deadline* deadline = nullptr;
  bool log = false;
  const std::vector<double>* start = nullptr;  // incumbent to start from, may be null
  double start_objective = 0.0;
  double cutoff_increment = 0.0;  // 0: CBC's choice
  CbcDeadlineHandler::Report report;
  std::function<void(CbcModel&)> add_generators;
  std::function<int(const double* values, OsiCuts& cuts)> check_candidate;
  std::function<void()> count_rejected;
};
PhaseOutcome solve_cbc_phase(OsiClpSolverInterface lp, const CbcPhase& phase);
// The phase's figures for details.phase; `objective_sign` turns CBC's minimised objective back.
nlohmann::json phase_json(const PhaseOutcome& phase, double objective_sign);

Score score_of(const TopFormulation& f, const std::vector<double>& values);
Distance distance_of(const TopFormulation& f, const double* values);

// LP noise on a score bound, relative to the bound, that rounding forgives.
inline constexpr double kScoreBoundNoise = 1e-6;
// The largest multiple of the scores' gcd not above a bound that may carry LP noise.
Score round_score_bound(double bound, Score granularity);
// Σ p_i y_i, the score as a row.
CoinPackedVector score_row(const TopFormulation& f);
// Drops targets from routes that do not fit (never expected: CBC's candidates pass an exact check).
bool repair_ranges(const Instance& instance, Solution& solution);

}  // namespace uavcover::mip
