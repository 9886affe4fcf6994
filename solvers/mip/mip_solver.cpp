#include "solvers/mip/mip_solver.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <numeric>
#include <optional>
#include <string>
#include <vector>

// CbcModel.hpp first: the other CBC headers rely on its declarations.
#include <CbcModel.hpp>

#include <CbcCutGenerator.hpp>
#include <CbcEventHandler.hpp>
#include <CbcHeuristic.hpp>
#include <CglFlowCover.hpp>
#include <CglGomory.hpp>
#include <CglKnapsackCover.hpp>
#include <CglMixedIntegerRounding2.hpp>
#include <CglProbing.hpp>
#include <CoinPackedMatrix.hpp>
#include <CoinPackedVector.hpp>
#include <OsiAuxInfo.hpp>
#include <OsiClpSolverInterface.hpp>
#include <OsiCuts.hpp>
#include <OsiRowCut.hpp>

#include "solvers/lp_deadline.h"
#include "solvers/lp_rows.h"
#include "solvers/mip/route_bound.h"
#include "solvers/mip/route_enumeration.h"
#include "solvers/mip/top_cuts.h"
#include "solvers/mip/top_formulation.h"
#include "solvers/nn/nn_solver.h"
#include "solvers/reachability.h"
#include "solvers/registry.h"

namespace uavcover {
namespace {

using mip::TopFormulation;

// Phase 2 accepts a new incumbent only when it is shorter by this much (CBC's default, 1e-5, is
// coarser than the 1e-6 to which phase 2's distances are promised).
constexpr double kDistanceCutoffIncrement = 1e-7;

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

// Arcs between deadline checks while the LP is built.
constexpr std::size_t kArcsPerCheck = 4096;

// The LP of docs/mip.md without an objective: columns x, y (binary) and f (continuous). Empty when
// the deadline came first (on 1 000 nodes there are a million arcs and two million flow rows).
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

struct PhaseSetup {
  const TopFormulation* formulation = nullptr;
  const Instance* instance = nullptr;
  const MipParams* params = nullptr;
  const Deadline* deadline = nullptr;
  std::shared_ptr<mip::CutCounters> counters;
  const std::vector<double>* start = nullptr;  // incumbent to start from, may be null
  double start_objective = 0.0;
  double cutoff_increment = 0.0;  // 0: CBC's choice (it finds the score's granularity itself)
  CbcDeadlineHandler::Report report;
};

PhaseOutcome run_phase(const OsiClpSolverInterface& lp, const PhaseSetup& setup) {
  PhaseOutcome outcome;
  outcome.ran = true;
  const auto started = std::chrono::steady_clock::now();
  const int log_level = setup.params->log ? 1 : 0;

  CbcModel model(lp);
  model.setLogLevel(log_level);
  model.messageHandler()->setLogLevel(log_level);
  model.solver()->messageHandler()->setLogLevel(log_level);
  model.setNumberThreads(0);
  limit_cbc_time(model, *setup.deadline);
  model.setNumberBeforeTrust(10);
  if (setup.cutoff_increment > 0.0) model.setCutoffIncrement(setup.cutoff_increment);

  // Solutions must pass our generator (route lengths, connectivity) before CBC accepts them.
  OsiBabSolver characteristics;
  characteristics.setSolverType(4);
  model.solver()->setAuxiliaryInfo(&characteristics);
  model.passInSolverCharacteristics(&characteristics);

  mip::CutOptions cut_options;
  cut_options.connectivity = setup.params->connectivity_cuts;
  cut_options.incompatibility = setup.params->incompatibility_cuts;
  mip::TopCutGenerator top_cuts(setup.formulation, setup.instance, cut_options, setup.deadline,
                                setup.counters);
  model.addCutGenerator(&top_cuts, 1, "top", true, true);
  CbcCutGenerator* top_generator = model.cutGenerator(model.numberCutGenerators() - 1);
  top_generator->setGlobalCuts(true);
  top_generator->setMustCallAgain(true);
  if (setup.params->cbc_cuts) add_cbc_cut_generators(model);

  // Only cheap rounding: the warm start supplies good incumbents, and CBC's sub-MIP heuristics
  // (RINS) cost far more time than they save on these models.
  CbcRounding rounding(model);
  model.addHeuristic(&rounding);

  CbcDeadlineHandler handler(setup.deadline, setup.report);
  model.passInEventHandler(&handler);

  if (setup.start != nullptr) {
    model.setBestSolution(setup.start->data(), static_cast<int>(setup.start->size()),
                          setup.start_objective, true);
  }
  // CBC's bound means something only once it has solved the root LP: a root LP cut short by the
  // deadline leaves no bound at all (CBC would report its incumbent as the best possible).
  bool root_solved = false;
  bool tree_lp_cut = false;  // the deadline stopped an LP inside the tree: CBC's bound is void
  if (!setup.deadline->expired()) {
    // A cold root LP on a large model takes longer than any limit: it runs under the deadline.
    auto* clp = dynamic_cast<OsiClpSolverInterface*>(model.solver());
    if (clp != nullptr) {
      solve_lp_within(*clp, *setup.deadline, [&model] { model.initialSolve(); });
    } else {
      model.initialSolve();
    }
    root_solved = model.solver()->isProvenOptimal() && !setup.deadline->expired();
    if (root_solved || model.solver()->isProvenPrimalInfeasible()) {
      const TreeLpWatch watch(model, *setup.deadline);
      model.branchAndBound();
      tree_lp_cut = watch.fired();
    }
  }

  outcome.stopped = setup.deadline->expired() || model.isSecondsLimitReached() || model.status() != 0;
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
  if (std::abs(after_cuts) < 1e50) outcome.root_after_cuts = after_cuts;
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

PhaseOutcome solve_phase(OsiClpSolverInterface lp, const PhaseSetup& setup) {
  if (setup.deadline->expired()) return stopped_before_cbc();
  long long nodes = 0;
  double time_s = 0.0;
  // The plain LP relaxation, solved apart: inside CBC the incumbent's cutoff may stop it early.
  double root_lp = std::numeric_limits<double>::quiet_NaN();
  {
    OsiClpSolverInterface relaxation(lp);
    relaxation.messageHandler()->setLogLevel(0);
    solve_lp_within(relaxation, *setup.deadline, [&relaxation] { relaxation.initialSolve(); });
    if (relaxation.isProvenOptimal()) root_lp = relaxation.getObjValue();
  }
  if (setup.deadline->expired()) return stopped_before_cbc(root_lp);
  for (int round = 0;; ++round) {
    PhaseOutcome outcome = run_phase(lp, setup);
    nodes += outcome.nodes;
    time_s += outcome.time_s;
    outcome.nodes = nodes;
    outcome.time_s = time_s;
    outcome.root_lp = root_lp;
    if (outcome.best.empty()) return outcome;
    OsiCuts violated;
    if (mip::separate_candidate(*setup.formulation, *setup.instance, outcome.best.data(), violated,
                                *setup.counters) == 0) {
      return outcome;
    }
    ++setup.counters->rejected_incumbents;
    if (round + 1 >= kMaxCandidateRounds || setup.deadline->expired()) {
      // Give up on this phase's incumbent; the caller's start solution stays valid.
      outcome.best = setup.start != nullptr ? *setup.start : std::vector<double>{};
      outcome.objective = setup.start != nullptr ? setup.start_objective : outcome.objective;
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

// The largest multiple of the scores' gcd not above a bound that may carry LP noise.
Score round_score_bound(double bound, Score granularity) {
  const double tolerance = 1e-6 * std::max(1.0, std::abs(bound));
  return static_cast<Score>(std::floor((bound + tolerance) / static_cast<double>(granularity))) *
         granularity;
}

// A deadline for a step that may take `share` of the time `deadline` has left.
Deadline share_of_time_left(const Deadline& deadline, double share) {
  const double left = deadline.remaining_s();
  return Deadline(std::isfinite(left) ? std::max(1e-3, left * share) : 0.0, deadline.stop_flag());
}

// Σ p_i y_i, the score as a row.
CoinPackedVector score_row(const TopFormulation& f) {
  CoinPackedVector row;
  for (int t = 1; t <= f.num_targets(); ++t) row.insert(f.y_column(t), static_cast<double>(f.score[static_cast<std::size_t>(t)]));
  return row;
}

// Drops targets from routes that do not fit (never expected: CBC's candidates pass an exact check).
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

class MipSolver final : public Solver {
 public:
  explicit MipSolver(MipParams params) : params_(params) {}
  std::string name() const override { return "mip"; }
  nlohmann::json parameters() const override { return params_.to_json(); }
  SolveResult solve(const Instance& instance, SolveContext& context) override;

 private:
  // The best of NN and (when registered) the warm-start heuristic's run, as a feasible solution.
  Solution warm_start(const Instance& instance, SolveContext& context, nlohmann::json& details) const;

  MipParams params_;
};

Solution MipSolver::warm_start(const Instance& instance, SolveContext& context,
                               nlohmann::json& details) const {
  Solution best = nearest_neighbour_routes(instance);
  std::string source = "nn";
  const std::string& heuristic = params_.warm_start_solver;
  const std::vector<std::string> names = solver_names();
  const bool registered = std::find(names.begin(), names.end(), heuristic) != names.end();
  const bool wanted = heuristic == "mmas-ls" || (heuristic == "mmas" && params_.warm_start_iterations > 0);
  if (wanted && registered && !context.deadline.expired()) {
    SolverOptions options;
    options.mmas.iterations = params_.warm_start_iterations;
    // A quarter of the time left at most: the MIP needs the rest.
    SolveContext sub;
    sub.seed = Rng::derive(context.seed, 0x6d6970 /* "mip" */).next();
    sub.deadline = share_of_time_left(context.deadline, 0.25);
    sub.threads = context.threads;
    const SolveResult found = make_solver(heuristic, options)->solve(instance, sub);
    if (is_better(objective(instance, found.solution), objective(instance, best))) {
      best = found.solution;
      source = heuristic;
    }
  }
  const Objective value = objective(instance, best);
  details["warm_start"] = {{"source", source}, {"score", value.score}, {"distance", value.distance}};
  return best;
}

SolveResult MipSolver::solve(const Instance& instance, SolveContext& context) {
  SolveResult result;
  nlohmann::json& details = result.stats.details;
  // Seconds spent in each step, for reports and for seeing where a time limit went.
  nlohmann::json& step_times = details["step_times_s"];
  double step_started = context.deadline.elapsed_s();
  const auto step_done = [&](const char* step) {
    const double now = context.deadline.elapsed_s();
    step_times[step] = now - step_started;
    step_started = now;
  };
  const TopFormulation formulation = mip::build_formulation(instance, context.deadline);
  step_done("preprocessing");
  if (formulation.cut_short) {
    // No model to solve before the deadline: the nearest-neighbour routes, and the bound every
    // routable target gives (valid on any matrix).
    result.solution = without_empty_routes(nearest_neighbour_routes(instance));
    result.stats.bound = static_cast<double>(routable_score(instance));
    result.stats.interrupted = true;
    details["stopped_in"] = "preprocessing";
    details["bound"] = *result.stats.bound;
    details["optimal"] = false;
    result.stats.time_s = context.deadline.elapsed_s();
    return result;
  }
  long long conflict_pairs = 0;
  for (const auto& row : formulation.incompatible) conflict_pairs += std::count(row.begin(), row.end(), 1);
  details["reachable_targets"] = formulation.num_targets();
  details["arcs"] = formulation.arcs.size();
  details["conflict_pairs"] = conflict_pairs / 2;

  Score reachable_score = 0;
  Score granularity = 0;
  for (int t = 1; t <= formulation.num_targets(); ++t) {
    reachable_score += formulation.score[static_cast<std::size_t>(t)];
    granularity = std::gcd(granularity, formulation.score[static_cast<std::size_t>(t)]);
  }
  if (granularity <= 0) granularity = 1;

  if (formulation.num_targets() == 0) {
    // Nothing is reachable: staying at the base is optimal in both phases.
    result.stats.optimal = true;
    result.stats.bound = 0.0;
    details["bound"] = 0;
    details["optimal"] = true;
    details["gap"] = 0.0;
    details["nodes"] = 0;
    details["cuts"] = {{"connectivity", 0}, {"incompatibility", 0}, {"infeasible_path", 0}};
    details["phase"] = {{"score", {{"ran", false}, {"proven", true}}},
                        {"distance", {{"ran", false}, {"proven", true}, {"method", "none"}}}};
    result.stats.time_s = context.deadline.elapsed_s();
    return result;
  }

  std::vector<double> start;
  bool have_start = false;
  Solution warm;
  if (params_.warm_start) {
    warm = warm_start(instance, context, details);
    have_start = mip::encode_solution(formulation, instance, warm, start);
  }
  Score start_score = have_start ? score_of(formulation, start) : 0;

  // The route bound caps the score before branch-and-cut starts.
  Score score_cap = reachable_score;
  std::optional<mip::RouteBound> route_bound_kept;  // its duals also serve phase 2
  if (params_.route_bound && !context.deadline.expired()) {
    mip::RouteBoundOptions bound_options;
    if (have_start) {
      // Enough once the bound rounds down to the start's score (with room for round_score_bound's
      // tolerance): that is the proof.
      const double next_step = static_cast<double>(start_score + granularity);
      bound_options.stop_below = next_step - 2e-6 * std::max(1.0, next_step);
    }
    route_bound_kept = mip::compute_route_bound(formulation, mip::local_routes(formulation, instance, warm), bound_options,
                                                share_of_time_left(context.deadline, params_.route_bound_share));
    const mip::RouteBound& route_bound = *route_bound_kept;
    details["route_bound"] = route_bound.to_json();
    if (std::isfinite(route_bound.bound)) {
      const Score rounded = round_score_bound(route_bound.bound, granularity);
      // Below a feasible score it would be an LP accident, never a proof: tests watch this flag.
      if (rounded < start_score) details["route_bound_below_start"] = true;
      score_cap = std::min(score_cap, std::max(start_score, rounded));
    }
    if (params_.route_enumeration && have_start && score_cap > start_score && std::isfinite(route_bound.bound) &&
        !context.deadline.expired()) {
      // Is there a solution one score step better than the start? Only routes the duals price
      // high enough can be part of it.
      const mip::RoutePacking packing =
          mip::pack_enumerated_routes(formulation, route_bound, start_score + granularity, mip::PackingGoal::most_score,
                                      mip::EnumerationOptions{}, share_of_time_left(context.deadline, params_.route_bound_share));
      details["route_enumeration"] = packing.to_json();
      if (packing.complete) {
        if (!packing.found) {
          score_cap = start_score;  // proven: nothing reaches the next score step
        } else {
          // A better solution than the start (its routes were enumerated, so they fit the range).
          std::vector<double> better;
          if (mip::encode_solution(formulation, instance, mip::global_routes(formulation, packing.routes), better)) {
            start = std::move(better);
            start_score = score_of(formulation, start);
            details["warm_start"]["source"] = "route-enumeration";
            details["warm_start"]["score"] = start_score;
            details["warm_start"]["distance"] = distance_of(formulation, start.data());
          }
        }
      }
    }
  }
  details["route_bound_cap"] = score_cap;
  step_done("warm_start_and_route_bound");

  // Without an LP (the deadline came while it was built) both phases are skipped as stopped.
  std::optional<OsiClpSolverInterface> built = build_lp(formulation, context.deadline);
  OsiClpSolverInterface lp = built ? std::move(*built) : OsiClpSolverInterface();
  if (built && score_cap < reachable_score) {
    // A valid cut: no solution scores more than the route bound.
    lp.addRow(score_row(formulation), -COIN_DBL_MAX, static_cast<double>(score_cap));
  }
  step_done("lp_build");
  auto counters = std::make_shared<mip::CutCounters>();

  // Phase 1: maximise the score (CBC minimises, so the objective is -score).
  for (int t = 1; built && t <= formulation.num_targets(); ++t) {
    lp.setObjCoeff(formulation.y_column(t), -static_cast<double>(formulation.score[static_cast<std::size_t>(t)]));
  }
  bool in_distance_phase = false;
  Score proven_score = 0;
  const auto report = [&](const CbcModel& model) {
    if (!context.progress) return;
    Progress progress;
    progress.iteration = model.getNodeCount();
    if (model.bestSolution() != nullptr) {
      std::vector<double> values(model.bestSolution(), model.bestSolution() + formulation.num_columns());
      progress.best_score = score_of(formulation, values);
      progress.best_distance = distance_of(formulation, values.data());
    }
    progress.bound = in_distance_phase ? static_cast<double>(proven_score)
                                       : static_cast<double>(std::min(
                                             score_cap, round_score_bound(-model.getBestPossibleObjValue(), granularity)));
    context.progress(progress);
  };

  PhaseSetup setup;
  setup.formulation = &formulation;
  setup.instance = &instance;
  setup.params = &params_;
  setup.deadline = &context.deadline;
  setup.counters = counters;
  setup.report = report;
  if (have_start) {
    setup.start = &start;
    setup.start_objective = -static_cast<double>(start_score);
  }
  // When the start already meets the route bound, phase 1 has nothing left to prove.
  const bool start_meets_cap = have_start && start_score >= score_cap;
  PhaseOutcome score_phase;
  if (!start_meets_cap) {
    if (built) {
      score_phase = solve_phase(lp, setup);
    } else {
      score_phase.stopped = true;
    }
  }
  step_done("score_phase");

  std::vector<double> best = score_phase.best.empty() ? (have_start ? start : std::vector<double>{})
                                                      : score_phase.best;
  const Score best_score = best.empty() ? 0 : score_of(formulation, best);
  Score score_bound = score_cap;
  if (std::isfinite(score_phase.bound)) {
    score_bound = std::min(score_cap, round_score_bound(-score_phase.bound, granularity));
  }
  score_bound = std::max(score_bound, best_score);
  const bool score_proven = score_phase.proven || best_score == score_bound;

  // Phase 2: the shortest set of routes with the proven score.
  PhaseOutcome distance_phase;
  bool distance_skipped_for_time = false;
  bool distance_by_routes = false;
  const bool distance_wanted = params_.distance_phase && score_proven && !best.empty();
  bool distance_enumerated = false;  // the distance bound's enumeration ran (complete or not)
  double distance_lower = -std::numeric_limits<double>::infinity();  // the distance bound, when finite
  const char* distance_method = "branch-and-cut";
  const auto prove_distance = [&](const std::vector<double>& solution, long long nodes, double time_s, const char* method) {
    best = solution;
    distance_by_routes = true;
    distance_method = method;
    distance_phase.ran = true;
    distance_phase.proven = true;
    distance_phase.best = best;
    distance_phase.objective = distance_phase.bound = distance_of(formulation, best.data());
    distance_phase.nodes = nodes;
    distance_phase.time_s = time_s;
  };
  // A complete least-distance packing at the optimal score, no longer than `limit`, is the phase-2
  // optimum (its routes were enumerated, so they fit the range).
  const auto accept_packing = [&](const mip::RoutePacking& packing, Distance limit, double time_s) {
    std::vector<double> shortest;
    if (packing.complete && packing.found && packing.best_score == best_score &&
        mip::encode_solution(formulation, instance, mip::global_routes(formulation, packing.routes), shortest) &&
        distance_of(formulation, shortest.data()) <= limit + kDistanceCutoffIncrement) {
      prove_distance(shortest, packing.nodes, time_s, "route-enumeration");
    }
  };
  // The proven solution's routes start both column generations below.
  const auto proven_routes = [&] {
    return mip::local_routes(formulation, instance, mip::decode_solution(formulation, best.data()));
  };
  if (distance_wanted && params_.route_bound && !context.deadline.expired()) {
    // The route LP of phase 2 (min distance, score at least the optimum) bounds the distance from
    // below; it proves the incumbent, or its duals leave few routes for a shortest packing. Its
    // threshold weighs the distance, so it usually leaves far fewer routes than the score bound's
    // (p3.3.r: 2 231 against 140 215), which is tried only when this one has no bound.
    const Distance incumbent = distance_of(formulation, best.data());
    mip::RouteBoundOptions lower_options;
    lower_options.stop_above = incumbent - kDistanceCutoffIncrement;
    const mip::RouteBound lower = mip::compute_distance_bound(formulation, proven_routes(), best_score, lower_options,
                                                              share_of_time_left(context.deadline, params_.route_bound_share));
    details["distance_route_bound"] = lower.to_json();
    if (std::isfinite(lower.bound)) distance_lower = lower.bound;
    if (std::isfinite(lower.bound) && lower.bound >= incumbent - kDistanceCutoffIncrement) {
      prove_distance(best, 0, lower.time_s, "route-bound");
    } else if (std::isfinite(lower.bound) && params_.route_enumeration && !context.deadline.expired()) {
      distance_enumerated = true;
      mip::EnumerationOptions enumeration_options;
      enumeration_options.known_distance = incumbent;
      const mip::RoutePacking packing = mip::pack_enumerated_routes(
          formulation, lower.prices(formulation), mip::distance_threshold(lower, incumbent), best_score,
          mip::PackingGoal::least_distance, enumeration_options,
          share_of_time_left(context.deadline, params_.route_bound_share));
      details["distance_bound_enumeration"] = packing.to_json();
      accept_packing(packing, incumbent, lower.time_s + packing.time_s);
    }
  }
  if (distance_wanted && !distance_by_routes && !distance_enumerated && params_.route_enumeration &&
      route_bound_kept && std::isfinite(route_bound_kept->bound) && !context.deadline.expired()) {
    // Every solution with the optimal score is made of routes above the threshold for that score:
    // the shortest packing of them is the proven phase-2 optimum. The threshold is tighter, and the
    // routes fewer, with the converged LP's duals: column generation that stopped early for the
    // score proof goes on here, from the proven solution's routes.
    if (route_bound_kept->reached_stop_below) {
      const mip::RouteBound converged = mip::compute_route_bound(formulation, proven_routes(), mip::RouteBoundOptions{},
                                                                 share_of_time_left(context.deadline, params_.route_bound_share));
      details["route_bound_distance_phase"] = converged.to_json();
      if (std::isfinite(converged.bound)) route_bound_kept = converged;
    }
    const mip::RoutePacking packing =
        mip::pack_enumerated_routes(formulation, *route_bound_kept, best_score, mip::PackingGoal::least_distance,
                                    mip::EnumerationOptions{}, share_of_time_left(context.deadline, params_.route_bound_share));
    details["distance_enumeration"] = packing.to_json();
    accept_packing(packing, distance_of(formulation, best.data()), packing.time_s);
  }
  if (distance_wanted && !distance_by_routes) {
    if (context.deadline.expired() || !built) {
      distance_skipped_for_time = true;
    } else {
      OsiClpSolverInterface distance_lp(lp);
      for (int t = 1; t <= formulation.num_targets(); ++t) distance_lp.setObjCoeff(formulation.y_column(t), 0.0);
      for (std::size_t a = 0; a < formulation.arcs.size(); ++a) {
        distance_lp.setObjCoeff(formulation.x_column(static_cast<int>(a)), formulation.arcs[a].length);
      }
      // Scores are integers: >= best - 0.5 is the same as = best.
      distance_lp.addRow(score_row(formulation), static_cast<double>(best_score) - 0.5, COIN_DBL_MAX);
      in_distance_phase = true;
      proven_score = best_score;
      setup.start = &best;
      setup.start_objective = distance_of(formulation, best.data());
      setup.cutoff_increment = kDistanceCutoffIncrement;
      distance_phase = solve_phase(distance_lp, setup);
      if (!distance_phase.best.empty() && score_of(formulation, distance_phase.best) == best_score &&
          distance_of(formulation, distance_phase.best.data()) <= distance_of(formulation, best.data())) {
        best = distance_phase.best;
      }
      // The distance bound stays valid beside CBC's (often far weaker) one: report the better.
      if (!distance_phase.proven && std::isfinite(distance_lower)) {
        distance_phase.bound = std::max(distance_phase.bound, distance_lower);
      }
    }
  }

  step_done("distance_phase");

  Solution solution = best.empty() ? Solution{} : mip::decode_solution(formulation, best.data());
  const bool repaired = repair_ranges(instance, solution);
  result.solution = without_empty_routes(std::move(solution));
  const Score final_score = objective(instance, result.solution).score;

  result.stats.optimal = score_proven && !repaired && final_score == score_bound;
  result.stats.bound = static_cast<double>(score_bound);
  result.stats.iterations = score_phase.nodes + distance_phase.nodes;
  result.stats.interrupted = score_phase.stopped || distance_phase.stopped || distance_skipped_for_time;
  details["bound"] = score_bound;
  details["optimal"] = result.stats.optimal;
  details["gap"] = score_bound > 0 ? static_cast<double>(score_bound - final_score) / static_cast<double>(score_bound) : 0.0;
  details["nodes"] = result.stats.iterations;
  details["cuts"] = {{"connectivity", counters->connectivity},
                     {"incompatibility", counters->incompatibility},
                     {"infeasible_path", counters->infeasible_path}};
  details["separation_calls"] = counters->calls;
  details["rejected_incumbents"] = counters->rejected_incumbents;
  details["root_lp_bound"] = std::isfinite(score_phase.root_lp) ? nlohmann::json(-score_phase.root_lp) : nlohmann::json(nullptr);
  details["phase"] = {{"score", phase_json(score_phase, -1.0)}, {"distance", phase_json(distance_phase, 1.0)}};
  details["phase"]["score"]["proven"] = score_proven;
  details["phase"]["distance"]["skipped_for_time"] = distance_skipped_for_time;
  details["phase"]["distance"]["method"] = distance_method;
  if (repaired) details["repaired"] = true;
  result.stats.time_s = context.deadline.elapsed_s();
  return result;
}

}  // namespace

std::unique_ptr<Solver> make_mip_solver(const MipParams& params) {
  params.validate();
  return std::make_unique<MipSolver>(params);
}

}  // namespace uavcover
