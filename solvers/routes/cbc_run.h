#pragma once
// One CBC branch-and-bound set up the way every model of this project wants it: CBC's log off
// (unless asked for), one thread (results must not depend on the thread count), CBC's own time
// limit and an event handler both tied to the Deadline, and the few settings the models change.
// The quiet set-up was copied into the MIP's phases, the route packing and the mmas-ls route pool;
// it lives here once (docs/architecture.md, "solvers/routes/").
#include <cmath>
#include <limits>
#include <vector>

// CbcModel.hpp first: the other CBC headers rely on its declarations.
#include <CbcModel.hpp>

#include <OsiClpSolverInterface.hpp>

#include "solvers/deadline.h"
#include "solvers/lp_deadline.h"

namespace uavcover {

// Models that minimise a distance accept a new incumbent only when it is shorter by this much
// (CBC's default, 1e-5, is coarser than the 1e-6 to which distances are promised).
inline constexpr double kDistanceCutoffIncrement = 1e-7;

// COIN reports "no value" (no bound, no root objective) as 1e50 or more.
inline bool is_coin_value(double value) { return std::abs(value) < 1e49; }

struct CbcSettings {
  bool log = false;  // CBC's and Clp's own log on stderr
  // Smallest improvement CBC accepts for a new incumbent; 0 keeps CBC's choice (it finds the
  // objective's granularity itself, else 1e-5).
  double cutoff_increment = 0.0;
  // Only solutions below this are wanted (CBC prunes against it); +infinity: no cutoff.
  double cutoff = std::numeric_limits<double>::infinity();
  int max_nodes = -1;            // -1: no node limit
  int number_strong = -1;        // candidates for strong branching; -1: CBC's default
  int number_before_trust = -1;  // strong-branching trials before pseudo-costs are trusted; -1: default
  // The search itself (CBC's time limit and event handler) stops this much before the deadline,
  // so that it usually ends between LPs with its bound intact; LPs stay watched to the deadline.
  double wind_down_s = 0.0;
  CbcDeadlineHandler::Report report;  // called on new incumbents and every second (may be empty)
};

class CbcRun {
 public:
  // CBC works on its own copy of `lp`; `deadline` must outlive the run.
  CbcRun(const OsiClpSolverInterface& lp, const Deadline& deadline, const CbcSettings& settings);
  CbcRun(const CbcRun&) = delete;
  CbcRun& operator=(const CbcRun&) = delete;

  // For what only one model adds (cut generators, heuristics, solver characteristics).
  CbcModel& model() { return model_; }
  const CbcModel& model() const { return model_; }

  // CBC's first incumbent (`values` has one entry per column; `objective` is its minimised cost).
  void set_start(const std::vector<double>& values, double objective);
  // The root LP as a cold Clp solve under the deadline (Clp's simplex sees neither CBC's limit nor
  // the stop flag). True when it was solved to optimality before the deadline.
  bool solve_root();
  // Branch and bound, with every LP in the tree watched by the deadline.
  void branch_and_bound();
  // The deadline stopped an LP inside the tree: CBC's bound (and "infeasible") mean nothing.
  bool tree_lp_cut() const { return tree_lp_cut_; }
  // The deadline, CBC's time limit or the stop flag ended the search.
  bool stopped() const;
  // The incumbent (one value per column), or null.
  const double* best_solution() const { return model_.bestSolution(); }

 private:
  const Deadline& deadline_;
  Deadline search_deadline_;  // deadline_, less the wind-down
  CbcModel model_;
  bool tree_lp_cut_ = false;
};

}  // namespace uavcover
