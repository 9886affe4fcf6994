#include "solvers/mip/arc_phase.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <utility>

// CbcModel.hpp first: the other CBC headers rely on its declarations.
#include <CbcModel.hpp>

#include <CbcCutGenerator.hpp>
#include <CbcHeuristic.hpp>
#include <CglFlowCover.hpp>
#include <CglGomory.hpp>
#include <CglKnapsackCover.hpp>
#include <CglMixedIntegerRounding2.hpp>
#include <CglProbing.hpp>
#include <OsiAuxInfo.hpp>
#include <OsiCuts.hpp>
#include <OsiRowCut.hpp>

#include "solvers/lp_rows.h"
#include "solvers/routes/cbc_run.h"

namespace uavcover::mip {
namespace {

// Arcs between deadline checks while the LP is built.
constexpr std::size_t kArcsPerCheck = 4096;

}  // namespace

std::optional<OsiClpSolverInterface> build_lp(const TopFormulation& f, const Deadline& deadline) {
  const double started = deadline.elapsed_s();
  const int columns = f.num_columns();
  std::vector<double> column_lower(static_cast<std::size_t>(columns), 0.0);
  std::vector<double> column_upper(static_cast<std::size_t>(columns), 1.0);
  const std::vector<double> objective(static_cast<std::size_t>(columns), 0.0);
  for (std::size_t a = 0; a < f.arcs.size(); ++a) {
    const int flow = f.f_column(static_cast<int>(a));
    if (flow < 0) continue;
    const double upper = f.flow_upper(static_cast<int>(a));
    column_upper[static_cast<std::size_t>(flow)] = std::max(0.0, upper);
    // An arc whose cheapest arrival is already past its latest one can never be used.
    if (f.flow_lower(static_cast<int>(a)) > upper) column_upper[static_cast<std::size_t>(f.x_column(static_cast<int>(a)))] = 0.0;
  }

  LpRows rows;
  const auto add_row = [&rows](const CoinPackedVector& row, double lower, double upper) { rows.add(row, lower, upper); };
  const double infinity = COIN_DBL_MAX;

  CoinPackedVector fleet;
  for (int arc : f.arcs_out[0]) fleet.insert(f.x_column(arc), 1.0);
  add_row(fleet, -infinity, static_cast<double>(f.uavs));

  for (int t = 1; t <= f.num_targets(); ++t) {
    if (deadline.expired()) return std::nullopt;
    const auto& in = f.arcs_in[static_cast<std::size_t>(t)];
    const auto& out = f.arcs_out[static_cast<std::size_t>(t)];
    CoinPackedVector enter;
    for (int arc : in) enter.insert(f.x_column(arc), 1.0);
    enter.insert(f.y_column(t), -1.0);
    add_row(enter, 0.0, 0.0);
    CoinPackedVector leave;
    for (int arc : out) leave.insert(f.x_column(arc), 1.0);
    leave.insert(f.y_column(t), -1.0);
    add_row(leave, 0.0, 0.0);
    // Distance flow: what leaves t is what arrived plus the next leg.
    CoinPackedVector flow;
    for (int arc : out) {
      flow.insert(f.f_column(arc), 1.0);
      flow.insert(f.x_column(arc), -f.arcs[static_cast<std::size_t>(arc)].length);
    }
    for (int arc : in) {
      if (f.arcs[static_cast<std::size_t>(arc)].tail == 0) {
        flow.insert(f.x_column(arc), -f.arcs[static_cast<std::size_t>(arc)].length);
      } else {
        flow.insert(f.f_column(arc), -1.0);
      }
    }
    add_row(flow, 0.0, 0.0);
  }
  for (std::size_t a = 0; a < f.arcs.size(); ++a) {
    if (a % kArcsPerCheck == 0 && deadline.expired()) return std::nullopt;
    const int arc = static_cast<int>(a);
    if (f.f_column(arc) < 0) continue;
    CoinPackedVector lower;
    lower.insert(f.f_column(arc), 1.0);
    lower.insert(f.x_column(arc), -f.flow_lower(arc));
    add_row(lower, 0.0, infinity);
    CoinPackedVector upper;
    upper.insert(f.f_column(arc), 1.0);
    upper.insert(f.x_column(arc), -f.flow_upper(arc));
    add_row(upper, -infinity, 0.0);
  }

  // Loading the gathered rows into Clp is one call that cannot be stopped, and takes longer than
  // gathering them (on 1 000 nodes: 14 s past a 20 s limit): not started when the time left is
  // less than twice the gathering time.
  if (deadline.expired() || deadline.remaining_s() < 2.0 * (deadline.elapsed_s() - started)) return std::nullopt;
  OsiClpSolverInterface lp;
  rows.load_into(lp, columns, column_lower.data(), column_upper.data(), objective.data());
  const int binaries = static_cast<int>(f.arcs.size()) + f.num_targets();
  for (int column = 0; column < binaries; ++column) lp.setInteger(column);
  return lp;
}

namespace {

void add_cbc_cut_generators(CbcModel& model) {
  // -1: at the root, then in the tree only while CBC finds them worthwhile. The generators are
  // copied by addCutGenerator.
  CglProbing probing;
  probing.setUsingObjective(1);
  probing.setMaxPass(1);
  probing.setMaxPassRoot(3);
  probing.setMaxProbe(10);
  probing.setMaxProbeRoot(100);
  probing.setMaxLook(20);
  probing.setMaxLookRoot(100);
  probing.setMaxElements(200);
  probing.setRowCuts(3);
  model.addCutGenerator(&probing, -1, "probing");
  CglGomory gomory;
  gomory.setLimit(300);
  model.addCutGenerator(&gomory, -1, "gomory");
  CglKnapsackCover knapsack;
  model.addCutGenerator(&knapsack, -1, "knapsack");
  CglMixedIntegerRounding2 rounding;
  model.addCutGenerator(&rounding, -1, "mir");
  CglFlowCover flow_cover;
  model.addCutGenerator(&flow_cover, -1, "flow-cover");
}

PhaseOutcome run_cbc_phase(const OsiClpSolverInterface& lp, const CbcPhase& phase) {
  PhaseOutcome outcome;
  outcome.ran = true;
  const auto started = std::chrono::steady_clock::now();

  CbcSettings settings;
  settings.log = phase.log;
  settings.number_before_trust = 10;
  settings.cutoff_increment = phase.cutoff_increment;
  settings.report = phase.report;
  CbcRun run(lp, *phase.deadline, settings);
  CbcModel& model = run.model();

  // Solutions must pass the model's generator (route lengths, connectivity) before CBC accepts them.
  OsiBabSolver characteristics;
  characteristics.setSolverType(4);
  model.solver()->setAuxiliaryInfo(&characteristics);
  model.passInSolverCharacteristics(&characteristics);
  phase.add_generators(model);

  // Only cheap rounding: the warm start supplies good incumbents, and CBC's sub-MIP heuristics
  // (RINS) cost far more time than they save on these models.
  CbcRounding rounding(model);
  model.addHeuristic(&rounding);

  if (phase.start != nullptr) run.set_start(*phase.start, phase.start_objective);
  // CBC's bound means something only once it has solved the root LP: a root LP cut short by the
  // deadline leaves no bound at all (CBC would report its incumbent as the best possible).
  bool root_solved = false;
  if (!phase.deadline->expired()) {
    // A cold root LP on a large model takes longer than any limit: it runs under the deadline.
    root_solved = run.solve_root();
    if (root_solved || model.solver()->isProvenPrimalInfeasible()) run.branch_and_bound();
  }
  // The deadline stopped an LP inside the tree: CBC's bound is void.
  const bool tree_lp_cut = run.tree_lp_cut();

  outcome.stopped = run.stopped();
  outcome.proven = model.isProvenOptimal() && !outcome.stopped;
  if (model.bestSolution() != nullptr) {
    outcome.best.assign(model.bestSolution(), model.bestSolution() + lp.getNumCols());
    outcome.objective = model.getObjValue();
  }
  if (outcome.proven) {
    outcome.bound = outcome.objective;
  } else if (root_solved && !tree_lp_cut) {
    outcome.bound = model.getBestPossibleObjValue();
  }  // else: no bound (-infinity)
  outcome.nodes = model.getNodeCount();
  const double after_cuts = model.rootObjectiveAfterCuts();
  if (is_coin_value(after_cuts)) outcome.root_after_cuts = after_cuts;
  outcome.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return outcome;
}

// CBC's final incumbent is checked once more: strong branching and heuristics may have accepted
// a point our generator never saw. If it is not a set of feasible routes, the cuts it violates
// join the model for good and the phase is solved again (rare: near-coincident targets or LP
// tolerances). Earlier incumbents were worse than the final one, so pruning against them never
// cut off more than the final cutoff does, and a valid final incumbent keeps the proof valid.
constexpr int kMaxCandidateRounds = 20;

// A phase the deadline stopped before CBC got the model (copying it, and checking the start
// solution, take seconds on large models).
PhaseOutcome stopped_before_cbc(double root_lp = std::numeric_limits<double>::quiet_NaN()) {
  PhaseOutcome outcome;
  outcome.stopped = true;
  outcome.root_lp = root_lp;
  return outcome;
}

}  // namespace

PhaseOutcome solve_cbc_phase(OsiClpSolverInterface lp, const CbcPhase& phase) {
  if (phase.deadline->expired()) return stopped_before_cbc();
  long long nodes = 0;
  double time_s = 0.0;
  // The plain LP relaxation, solved apart: inside CBC the incumbent's cutoff may stop it early.
  double root_lp = std::numeric_limits<double>::quiet_NaN();
  {
    OsiClpSolverInterface relaxation(lp);
    relaxation.messageHandler()->setLogLevel(0);
    solve_lp_within(relaxation, *phase.deadline, [&relaxation] { relaxation.initialSolve(); });
    if (relaxation.isProvenOptimal()) root_lp = relaxation.getObjValue();
  }
  if (phase.deadline->expired()) return stopped_before_cbc(root_lp);
  for (int round = 0;; ++round) {
    PhaseOutcome outcome = run_cbc_phase(lp, phase);
    nodes += outcome.nodes;
    time_s += outcome.time_s;
    outcome.nodes = nodes;
    outcome.time_s = time_s;
    outcome.root_lp = root_lp;
    if (outcome.best.empty()) return outcome;
    OsiCuts violated;
    if (phase.check_candidate(outcome.best.data(), violated) == 0) return outcome;
    phase.count_rejected();
    if (round + 1 >= kMaxCandidateRounds || phase.deadline->expired()) {
      // Give up on this phase's incumbent; the caller's start solution stays valid.
      outcome.best = phase.start != nullptr ? *phase.start : std::vector<double>{};
      outcome.objective = phase.start != nullptr ? phase.start_objective : outcome.objective;
      outcome.proven = false;
      outcome.stopped = true;
      return outcome;
    }
    for (int k = 0; k < violated.sizeRowCuts(); ++k) {
      const OsiRowCut& cut = violated.rowCut(k);
      lp.addRow(cut.row(), cut.lb(), cut.ub());
    }
  }
}

PhaseOutcome solve_phase(OsiClpSolverInterface lp, const PhaseSetup& setup) {
  CbcPhase phase;
  phase.deadline = setup.deadline;
  phase.log = setup.params->log;
  phase.start = setup.start;
  phase.start_objective = setup.start_objective;
  phase.cutoff_increment = setup.cutoff_increment;
  phase.report = setup.report;
  phase.add_generators = [&setup](CbcModel& model) {
    CutOptions cut_options;
    cut_options.connectivity = setup.params->connectivity_cuts;
    cut_options.incompatibility = setup.params->incompatibility_cuts;
    TopCutGenerator top_cuts(setup.formulation, setup.instance, cut_options, setup.deadline, setup.counters);
    model.addCutGenerator(&top_cuts, 1, "top", true, true);
    CbcCutGenerator* top_generator = model.cutGenerator(model.numberCutGenerators() - 1);
    top_generator->setGlobalCuts(true);
    top_generator->setMustCallAgain(true);
    if (setup.params->cbc_cuts) add_cbc_cut_generators(model);
  };
  phase.check_candidate = [&setup](const double* values, OsiCuts& cuts) {
    return separate_candidate(*setup.formulation, *setup.instance, values, cuts, *setup.counters);
  };
  phase.count_rejected = [&setup] { ++setup.counters->rejected_incumbents; };
  return solve_cbc_phase(std::move(lp), phase);
}

Score score_of(const TopFormulation& f, const std::vector<double>& values) {
  Score score = 0;
  for (int t = 1; t <= f.num_targets(); ++t) {
    if (values[static_cast<std::size_t>(f.y_column(t))] > 0.5) score += f.score[static_cast<std::size_t>(t)];
  }
  return score;
}

Distance distance_of(const TopFormulation& f, const double* values) {
  Distance total = 0.0;
  for (std::size_t a = 0; a < f.arcs.size(); ++a) {
    if (values[f.x_column(static_cast<int>(a))] > 0.5) total += f.arcs[a].length;
  }
  return total;
}

Score round_score_bound(double bound, Score granularity) {
  const double tolerance = kScoreBoundNoise * std::max(1.0, std::abs(bound));
  return static_cast<Score>(std::floor((bound + tolerance) / static_cast<double>(granularity))) *
         granularity;
}

CoinPackedVector score_row(const TopFormulation& f) {
  CoinPackedVector row;
  for (int t = 1; t <= f.num_targets(); ++t) row.insert(f.y_column(t), static_cast<double>(f.score[static_cast<std::size_t>(t)]));
  return row;
}

bool repair_ranges(const Instance& instance, Solution& solution) {
  bool repaired = false;
  for (Route& route : solution.routes) {
    while (!route.targets.empty() && !fits_range(route_length(instance, route), instance.flight_range())) {
      std::size_t drop = 0;
      Distance shortest = std::numeric_limits<Distance>::infinity();
      for (std::size_t k = 0; k < route.targets.size(); ++k) {
        Route without = route;
        without.targets.erase(without.targets.begin() + static_cast<std::ptrdiff_t>(k));
        const Distance length = route_length(instance, without);
        if (length < shortest) {
          shortest = length;
          drop = k;
        }
      }
      route.targets.erase(route.targets.begin() + static_cast<std::ptrdiff_t>(drop));
      repaired = true;
    }
  }
  return repaired;
}

nlohmann::json phase_json(const PhaseOutcome& phase, double objective_sign) {
  const auto number_or_null = [](double value) -> nlohmann::json {
    if (std::isfinite(value)) return value;
    return nullptr;
  };
  return {{"ran", phase.ran},
          {"proven", phase.proven},
          {"stopped", phase.stopped},
          {"objective", phase.best.empty() ? nlohmann::json(nullptr) : number_or_null(objective_sign * phase.objective)},
          {"bound", number_or_null(objective_sign * phase.bound)},
          {"nodes", phase.nodes},
          {"time_s", phase.time_s},
          {"root_lp", number_or_null(objective_sign * phase.root_lp)},
          {"root_after_cuts", number_or_null(objective_sign * phase.root_after_cuts)}};
}

}  // namespace uavcover::mip
