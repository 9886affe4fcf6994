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

#include <OsiClpSolverInterface.hpp>

#include "solvers/mip/arc_phase.h"
#include "solvers/mip/fleet_edge_bound.h"
#include "solvers/mip/mip_memory.h"
#include "solvers/mip/orienteering.h"
#include "solvers/mip/route_bound.h"
#include "solvers/mip/route_enumeration.h"
#include "solvers/mip/top_cuts.h"
#include "solvers/mip/top_formulation.h"
#include "solvers/nn/nn_solver.h"
#include "solvers/reachability.h"
#include "solvers/routes/cbc_run.h"

namespace uavcover {
namespace {

using mip::PhaseOutcome;
using mip::PhaseSetup;
using mip::TopFormulation;
using mip::distance_of;
using mip::kScoreBoundNoise;
using mip::phase_json;
using mip::repair_ranges;
using mip::round_score_bound;
using mip::score_of;
using mip::score_row;

// ---- The solve as a pipeline of named stages over one proof state (docs/mip.md, "The proof
// pipeline"). Each stage returns a typed report; the details are written once, from the reports.

// The share of the time left that the warm-start heuristic may take: the proof needs the rest,
// and the heuristic's best solutions come early (docs/mip.md, "Warm start").
constexpr double kWarmStartShare = 0.25;
// Score column generation may stop once its bound is below the next score step by twice the LP
// noise round_score_bound forgives: the bound then rounds down to the start's score, the proof.
constexpr double kStopBelowMargin = 2.0 * kScoreBoundNoise;
// Seconds the bound of a run cut short in preprocessing may spend on shortest paths, past the
// deadline (`--time-limit` promises the end within a second of it).
constexpr double kCutShortBoundGrace_s = 0.2;

// Seconds spent in each step of the solve, for reports and for seeing where a time limit went.
class StepTimes {
 public:
  explicit StepTimes(const Deadline& deadline) : deadline_(deadline), started_(deadline.elapsed_s()) {}
  void done(const char* step) {
    const double now = deadline_.elapsed_s();
    times_[step] = now - started_;
    started_ = now;
  }
  const nlohmann::json& json() const { return times_; }

 private:
  const Deadline& deadline_;
  double started_;
  nlohmann::json times_ = nlohmann::json::object();
};

// What the stages have proven so far.
struct ProofState {
  // The incumbent in the formulation's columns (empty when there is none) and its score.
  std::vector<double> incumbent;
  Score incumbent_score = 0;
  // No solution scores more: the reachable targets' score, lowered by the score stages.
  Score score_cap = 0;
  // Set by score branch-and-cut: the proven upper bound on the score, and whether the incumbent meets it.
  Score score_bound = 0;
  bool score_proven = false;
  // The score bound whose duals the distance enumeration may use (when finite).
  std::optional<mip::ScoreBound> route_bound;
  // Set by distance column generation when finite: no solution at the proven score is shorter.
  double distance_lower = -std::numeric_limits<double>::infinity();
  // The distance proof by routes, when a route stage gave one (method, nodes, time).
  std::optional<PhaseOutcome> distance_by_routes;
  const char* distance_method = "branch-and-cut";
};

struct WarmStartReport {
  std::string source;  // "nn" or the heuristic's name
  Objective value;
  Solution solution;
};

struct ScoreColumnGenerationReport {
  mip::ScoreBound bound;
  bool below_start = false;  // it rounded below a feasible score: an LP accident, never a proof
};

struct FleetEdgeBoundReport {
  mip::FleetEdgeBound bound;
  Score cap_before = 0;  // the score cap it started from
  bool below_start = false;  // it rounded below a feasible score: an LP accident, never a proof
};

struct ScoreEnumerationReport {
  mip::RoutePacking packing;
  std::optional<Objective> better_start;  // it found a solution one score step above the start
};

struct ScoreBranchingReport {
  mip::ScoreBranching branching;
  std::optional<Objective> better_start;  // a solution above the start met in the tree
};

struct DistanceColumnGenerationReport {
  mip::DistanceBound bound;
};

struct DistanceEnumerationReport {
  // From the distance bound's duals ("distance_bound_enumeration"), else from the score bound's
  // ("distance_enumeration"), which column generation may first have run on to convergence
  // ("route_bound_distance_phase").
  bool from_distance_bound = false;
  std::optional<mip::ScoreBound> converged;
  mip::RoutePacking packing;
};

struct BranchAndCutReport {
  PhaseOutcome phase;
  bool skipped_for_time = false;  // wanted, but no time or no LP was left for it
};

// Every report of one solve, in stage order; absent where the stage did not run.
struct StageReports {
  std::optional<WarmStartReport> warm_start;
  std::optional<ScoreColumnGenerationReport> score_column_generation;
  std::optional<FleetEdgeBoundReport> fleet_edge_bound;
  std::optional<ScoreEnumerationReport> score_enumeration;
  std::optional<ScoreBranchingReport> score_branching;
  BranchAndCutReport score_branch_and_cut;
  std::optional<DistanceColumnGenerationReport> distance_column_generation;
  std::optional<DistanceEnumerationReport> distance_enumeration;
  BranchAndCutReport distance_branch_and_cut;
};

class ProofPipeline {
 public:
  ProofPipeline(const TopFormulation& formulation, const Instance& instance, const MipParams& params,
                const WarmStartHeuristic& heuristic, SolveContext& context)
      : f_(formulation), instance_(instance), params_(params), heuristic_(heuristic), context_(context),
        counters_(std::make_shared<mip::CutCounters>()) {
    for (int t = 1; t <= f_.num_targets(); ++t) {
      reachable_score_ += f_.score[static_cast<std::size_t>(t)];
      granularity_ = std::gcd(granularity_, f_.score[static_cast<std::size_t>(t)]);
    }
    if (granularity_ <= 0) granularity_ = 1;
    state_.score_cap = reachable_score_;
  }

  // The best of NN and the warm-start heuristic: the incumbent every later stage starts from.
  std::optional<WarmStartReport> warm_start();
  // The route bound caps the score before branch-and-cut starts; it proves the start optimal when
  // it rounds down to its score.
  std::optional<ScoreColumnGenerationReport> score_column_generation(const std::optional<WarmStartReport>& warm);
  // m >= 2 on a symmetric closed tour: the scaled one-route edge LP caps the score (and the
  // Lagrangian form at column generation's last duals), unless the cap already meets the start.
  std::optional<FleetEdgeBoundReport> fleet_edge_bound();
  // Is there a solution one score step better than the start? Only routes the duals price high
  // enough can be part of it.
  std::optional<ScoreEnumerationReport> score_enumeration();
  // When a gap is left: branch-and-price on the route LP, from column generation's columns.
  std::optional<ScoreBranchingReport> score_branching();
  // The arc model, capped by the score the route stages proved (none when the deadline came first).
  void build_arc_model();
  // Maximises the score over the arc model, unless the start already meets the cap.
  BranchAndCutReport score_branch_and_cut();
  bool distance_wanted() const { return params_.distance_phase && state_.score_proven && !state_.incumbent.empty(); }
  // The route LP of phase 2 (min distance, score at least the optimum) bounds the distance from
  // below; it proves the incumbent, or its duals leave few routes for a shortest packing.
  std::optional<DistanceColumnGenerationReport> distance_column_generation();
  // The shortest packing of the routes a shorter solution at the proven score would need.
  std::optional<DistanceEnumerationReport> distance_enumeration(const std::optional<DistanceColumnGenerationReport>& lower);
  // Minimises the distance over the arc model with the score fixed, unless a route stage proved it.
  BranchAndCutReport distance_branch_and_cut();

  const ProofState& state() const { return state_; }
  const mip::CutCounters& counters() const { return *counters_; }

 private:
  std::vector<std::vector<int>> incumbent_routes() const {
    return mip::local_routes(f_, instance_, mip::decode_solution(f_, state_.incumbent.data()));
  }
  Deadline stage_deadline() const { return share_of_time_left(context_.deadline, params_.route_bound_share); }
  static_assert(MipParams::kMaxSubsetRowCuts == mip::RouteBoundOptions::kMaxSubsetRowCuts,
                "the parameter's range is what column generation can hold");
  mip::RouteBoundOptions route_bound_options() const {
    mip::RouteBoundOptions options;
    options.dual_smoothing = params_.dual_smoothing;
    options.subset_row_cuts = params_.subset_row_cuts;
    options.limited_memory_cuts = params_.limited_memory_cuts;
    return options;
  }
  mip::EnumerationOptions enumeration_options() const {
    mip::EnumerationOptions options;
    options.label_limit = params_.enumeration_labels;
    return options;
  }
  // There is a start, a finite route bound to go on from, a score step left above the start and time.
  bool route_bound_leaves_gap() const {
    return !state_.incumbent.empty() && state_.route_bound && std::isfinite(state_.route_bound->bound) &&
           state_.score_cap > state_.incumbent_score && !context_.deadline.expired();
  }
  // The routes (local numbering) become the incumbent when they encode as a solution; its objective.
  std::optional<Objective> take_incumbent(const std::vector<std::vector<int>>& routes);
  void prove_distance(std::vector<double> solution, long long nodes, double time_s, const char* method);
  void accept_packing(const mip::RoutePacking& packing, Distance limit, double time_s);
  PhaseSetup phase_setup();
  void report_progress(const CbcModel& model) const;
  // A route stage's progress: its iterations (pricing rounds, tree nodes) and its bound on the score.
  void report_stage_progress(const char* stage, long long iteration, double bound) const;

  const TopFormulation& f_;
  const Instance& instance_;
  const MipParams& params_;
  const WarmStartHeuristic& heuristic_;
  SolveContext& context_;
  std::shared_ptr<mip::CutCounters> counters_;
  Score reachable_score_ = 0;
  Score granularity_ = 0;
  ProofState state_;
  std::optional<OsiClpSolverInterface> arc_model_;
  bool in_distance_phase_ = false;
};

std::optional<WarmStartReport> ProofPipeline::warm_start() {
  if (!params_.warm_start) return std::nullopt;
  WarmStartReport report;
  report.solution = nearest_neighbour_routes(instance_);
  report.source = "nn";
  if (heuristic_.solve && !context_.deadline.expired()) {
    SolveContext sub;
    // The run's own seed: the MIP starts from what `solve --solver <heuristic> --seed S` returns
    // (the heuristic is the only randomness in the MIP, so no stream needs keeping apart).
    sub.seed = context_.seed;
    sub.deadline = share_of_time_left(context_.deadline, kWarmStartShare);
    sub.threads = context_.threads;
    Solution found = heuristic_.solve(instance_, sub);
    if (is_better(objective(instance_, found), objective(instance_, report.solution))) {
      report.solution = std::move(found);
      report.source = heuristic_.name;
    }
  }
  report.value = objective(instance_, report.solution);
  if (mip::encode_solution(f_, instance_, report.solution, state_.incumbent)) {
    state_.incumbent_score = score_of(f_, state_.incumbent);
  } else {
    state_.incumbent.clear();
  }
  return report;
}

std::optional<ScoreColumnGenerationReport> ProofPipeline::score_column_generation(
    const std::optional<WarmStartReport>& warm) {
  if (!params_.route_bound || context_.deadline.expired()) return std::nullopt;
  const bool have_start = !state_.incumbent.empty();
  mip::RouteBoundOptions options = route_bound_options();
  if (have_start) {
    const double next_step = static_cast<double>(state_.incumbent_score + granularity_);
    options.stop_below = next_step - kStopBelowMargin * std::max(1.0, next_step);
  }
  if (context_.progress) {
    options.on_round = [this](int rounds, double bound) { report_stage_progress("route bound", rounds, bound); };
  }
  ScoreColumnGenerationReport report;
  report.bound = mip::compute_score_bound(f_, mip::local_routes(f_, instance_, warm ? warm->solution : Solution{}),
                                          options, stage_deadline());
  state_.route_bound = report.bound;
  if (std::isfinite(report.bound.bound)) {
    const Score start_score = have_start ? state_.incumbent_score : 0;
    const Score rounded = round_score_bound(report.bound.bound, granularity_);
    report.below_start = rounded < start_score;
    state_.score_cap = std::min(state_.score_cap, std::max(start_score, rounded));
  }
  return report;
}

std::optional<FleetEdgeBoundReport> ProofPipeline::fleet_edge_bound() {
  const bool have_start = !state_.incumbent.empty();
  const Score start_score = have_start ? state_.incumbent_score : 0;
  if (!params_.fleet_edge_bound || f_.uavs < 2 || state_.score_cap <= start_score || context_.deadline.expired() ||
      !mip::symmetric_closed_tours(f_, instance_)) {
    return std::nullopt;
  }
  FleetEdgeBoundReport report;
  report.cap_before = state_.score_cap;
  // Without duals: the Lagrangian form at column generation's last duals is never below the scaled
  // LP (LP duality) and was far above it on ch150 (docs/mip.md), so it is not evaluated here.
  report.bound = mip::compute_fleet_edge_bound(f_, instance_, {}, stage_deadline());
  const double best = report.bound.bound;
  if (std::isfinite(best)) {
    const Score rounded = round_score_bound(best, granularity_);
    report.below_start = rounded < start_score;
    state_.score_cap = std::min(state_.score_cap, std::max(start_score, rounded));
  }
  return report;
}

std::optional<ScoreEnumerationReport> ProofPipeline::score_enumeration() {
  if (!params_.route_enumeration || !route_bound_leaves_gap()) return std::nullopt;
  ScoreEnumerationReport report;
  report.packing = mip::pack_enumerated_routes(f_, *state_.route_bound, state_.incumbent_score + granularity_,
                                               mip::PackingGoal::most_score, enumeration_options(),
                                               stage_deadline());
  const mip::RoutePacking& packing = report.packing;
  if (!packing.complete) {
    // Every solution above the start is a packing of the listed routes: the bound of the packing's
    // search caps them all.
    if (std::isfinite(packing.score_bound)) {
      const Score rounded = round_score_bound(packing.score_bound, granularity_);
      state_.score_cap = std::min(state_.score_cap, std::max(state_.incumbent_score, rounded));
    }
    return report;
  }
  if (!packing.found) {
    state_.score_cap = state_.incumbent_score;  // proven: nothing reaches the next score step
    return report;
  }
  // A better solution than the start (its routes were enumerated, so they fit the range), and an
  // optimal one: every solution scoring at least the target has all its routes in the listing, so
  // none scores more than the packing's optimum.
  report.better_start = take_incumbent(packing.routes);
  if (report.better_start) {
    state_.score_cap = std::min(state_.score_cap, std::max(state_.incumbent_score, packing.best_score));
  }
  return report;
}

std::optional<Objective> ProofPipeline::take_incumbent(const std::vector<std::vector<int>>& routes) {
  std::vector<double> encoded;
  if (!mip::encode_solution(f_, instance_, mip::global_routes(f_, routes), encoded)) return std::nullopt;
  state_.incumbent = std::move(encoded);
  state_.incumbent_score = score_of(f_, state_.incumbent);
  return Objective{state_.incumbent_score, distance_of(f_, state_.incumbent.data())};
}

std::optional<ScoreBranchingReport> ProofPipeline::score_branching() {
  if (!params_.branch_and_price || !route_bound_leaves_gap()) return std::nullopt;
  ScoreBranchingReport report;
  mip::BranchingOptions branching;
  branching.step = granularity_;
  branching.relative_margin = kStopBelowMargin;
  if (context_.progress) {
    branching.on_node = [this](int nodes, double bound, Score) {
      report_stage_progress("branch-and-price", nodes, bound);
    };
  }
  report.branching = mip::branch_on_targets(f_, *state_.route_bound, state_.incumbent_score, branching,
                                            route_bound_options(), stage_deadline());
  const mip::ScoreBranching& tree = report.branching;
  // The tree's routes were priced within the range; encode_solution checks them once more.
  if (!tree.solution.empty() && tree.incumbent > state_.incumbent_score) {
    report.better_start = take_incumbent(tree.solution);
  }
  if (tree.proven && state_.incumbent_score >= tree.incumbent) {
    state_.score_cap = state_.incumbent_score;  // proven: nothing reaches the next score step
  } else if (std::isfinite(tree.bound)) {
    state_.score_cap =
        std::min(state_.score_cap, std::max(state_.incumbent_score, round_score_bound(tree.bound, granularity_)));
  }
  return report;
}

void ProofPipeline::build_arc_model() {
  arc_model_ = build_lp(f_, context_.deadline);
  if (arc_model_ && state_.score_cap < reachable_score_) {
    // A valid cut: no solution scores more than the route bound.
    arc_model_->addRow(score_row(f_), -COIN_DBL_MAX, static_cast<double>(state_.score_cap));
  }
  // Phase 1 maximises the score (CBC minimises, so the objective is −score).
  for (int t = 1; arc_model_ && t <= f_.num_targets(); ++t) {
    arc_model_->setObjCoeff(f_.y_column(t), -static_cast<double>(f_.score[static_cast<std::size_t>(t)]));
  }
}

void ProofPipeline::report_progress(const CbcModel& model) const {
  if (!context_.progress) return;
  Progress progress;
  progress.stage = in_distance_phase_ ? "distance branch-and-cut" : "score branch-and-cut";
  progress.iteration = model.getNodeCount();
  if (model.bestSolution() != nullptr) {
    std::vector<double> values(model.bestSolution(), model.bestSolution() + f_.num_columns());
    progress.best_score = score_of(f_, values);
    progress.best_distance = distance_of(f_, values.data());
  }
  progress.bound = in_distance_phase_
                       ? static_cast<double>(state_.incumbent_score)
                       : static_cast<double>(std::min(state_.score_cap,
                                                      round_score_bound(-model.getBestPossibleObjValue(), granularity_)));
  context_.progress(progress);
}

void ProofPipeline::report_stage_progress(const char* stage, long long iteration, double bound) const {
  Progress progress;
  progress.stage = stage;
  progress.iteration = iteration;
  if (!state_.incumbent.empty()) {
    progress.best_score = state_.incumbent_score;
    progress.best_distance = distance_of(f_, state_.incumbent.data());
  }
  if (std::isfinite(bound)) progress.bound = bound;
  context_.progress(progress);
}

PhaseSetup ProofPipeline::phase_setup() {
  PhaseSetup setup;
  setup.formulation = &f_;
  setup.instance = &instance_;
  setup.params = &params_;
  setup.deadline = &context_.deadline;
  setup.counters = counters_;
  setup.report = [this](const CbcModel& model) { report_progress(model); };
  return setup;
}

BranchAndCutReport ProofPipeline::score_branch_and_cut() {
  BranchAndCutReport report;
  const bool have_start = !state_.incumbent.empty();
  // When the start already meets the route bound, phase 1 has nothing left to prove.
  if (!(have_start && state_.incumbent_score >= state_.score_cap)) {
    if (arc_model_) {
      PhaseSetup setup = phase_setup();
      if (have_start) {
        setup.start = &state_.incumbent;
        setup.start_objective = -static_cast<double>(state_.incumbent_score);
      }
      report.phase = solve_phase(*arc_model_, setup);
    } else {
      report.phase.stopped = true;
    }
  }
  const PhaseOutcome& phase = report.phase;
  if (!phase.best.empty()) state_.incumbent = phase.best;
  state_.incumbent_score = state_.incumbent.empty() ? 0 : score_of(f_, state_.incumbent);
  state_.score_bound = state_.score_cap;
  if (std::isfinite(phase.bound)) {
    state_.score_bound = std::min(state_.score_cap, round_score_bound(-phase.bound, granularity_));
  } else if (std::isfinite(phase.root_lp)) {
    // CBC left no bound (the deadline voided it, or came before its root): the plain LP
    // relaxation, solved to optimality before CBC, still bounds the score.
    state_.score_bound = std::min(state_.score_cap, round_score_bound(-phase.root_lp, granularity_));
  }
  state_.score_bound = std::max(state_.score_bound, state_.incumbent_score);
  state_.score_proven = phase.proven || state_.incumbent_score == state_.score_bound;
  return report;
}

void ProofPipeline::prove_distance(std::vector<double> solution, long long nodes, double time_s, const char* method) {
  state_.incumbent = std::move(solution);
  state_.distance_method = method;
  PhaseOutcome proof;
  proof.ran = true;
  proof.proven = true;
  proof.best = state_.incumbent;
  proof.objective = proof.bound = distance_of(f_, state_.incumbent.data());
  proof.nodes = nodes;
  proof.time_s = time_s;
  state_.distance_by_routes = std::move(proof);
}

// A complete least-distance packing at the optimal score, no longer than `limit`, is the phase-2
// optimum (its routes were enumerated, so they fit the range).
void ProofPipeline::accept_packing(const mip::RoutePacking& packing, Distance limit, double time_s) {
  std::vector<double> shortest;
  if (packing.complete && packing.found && packing.best_score == state_.incumbent_score &&
      mip::encode_solution(f_, instance_, mip::global_routes(f_, packing.routes), shortest) &&
      distance_of(f_, shortest.data()) <= limit + kDistanceCutoffIncrement) {
    prove_distance(std::move(shortest), packing.nodes, time_s, "route-enumeration");
  }
}

std::optional<DistanceColumnGenerationReport> ProofPipeline::distance_column_generation() {
  if (!distance_wanted() || !params_.route_bound || context_.deadline.expired()) return std::nullopt;
  const Distance incumbent = distance_of(f_, state_.incumbent.data());
  mip::RouteBoundOptions options = route_bound_options();
  options.stop_above = incumbent - kDistanceCutoffIncrement;
  DistanceColumnGenerationReport report;
  report.bound = mip::compute_distance_bound(f_, incumbent_routes(), state_.incumbent_score, options, stage_deadline());
  if (std::isfinite(report.bound.bound)) state_.distance_lower = report.bound.bound;
  if (std::isfinite(report.bound.bound) && report.bound.bound >= incumbent - kDistanceCutoffIncrement) {
    prove_distance(state_.incumbent, 0, report.bound.time_s, "route-bound");
  }
  return report;
}

std::optional<DistanceEnumerationReport> ProofPipeline::distance_enumeration(
    const std::optional<DistanceColumnGenerationReport>& lower) {
  if (!distance_wanted() || state_.distance_by_routes || !params_.route_enumeration || context_.deadline.expired()) {
    return std::nullopt;
  }
  DistanceEnumerationReport report;
  const Distance incumbent = distance_of(f_, state_.incumbent.data());
  if (lower && std::isfinite(lower->bound.bound)) {
    // Its threshold weighs the distance, so it usually leaves far fewer routes than the score
    // bound's (p3.3.r: 2 231 against 140 215), which is tried only when this one has no bound.
    report.from_distance_bound = true;
    mip::EnumerationOptions options = enumeration_options();
    options.known_distance = incumbent;
    report.packing = mip::pack_enumerated_routes(f_, lower->bound.prices(f_), mip::distance_threshold(lower->bound, incumbent),
                                                 state_.incumbent_score, mip::PackingGoal::least_distance, options,
                                                 stage_deadline());
    accept_packing(report.packing, incumbent, lower->bound.time_s + report.packing.time_s);
    return report;
  }
  if (!state_.route_bound || !std::isfinite(state_.route_bound->bound)) return std::nullopt;
  // Every solution with the optimal score is made of routes above the threshold for that score:
  // the shortest packing of them is the proven phase-2 optimum. The threshold is tighter, and the
  // routes fewer, with the converged LP's duals: column generation that stopped early for the
  // score proof goes on here, from the proven solution's routes.
  if (state_.route_bound->reached_stop) {
    // Without subset-row cuts: the enumeration prices at a point without them, which is never
    // tighter than the converged LP's own duals.
    mip::RouteBoundOptions options = route_bound_options();
    options.subset_row_cuts = 0;
    report.converged = mip::compute_score_bound(f_, incumbent_routes(), options, stage_deadline());
    if (std::isfinite(report.converged->bound)) state_.route_bound = report.converged;
  }
  report.packing = mip::pack_enumerated_routes(f_, *state_.route_bound, state_.incumbent_score,
                                               mip::PackingGoal::least_distance, enumeration_options(),
                                               stage_deadline());
  accept_packing(report.packing, incumbent, report.packing.time_s);
  return report;
}

BranchAndCutReport ProofPipeline::distance_branch_and_cut() {
  BranchAndCutReport report;
  if (!distance_wanted() || state_.distance_by_routes) return report;
  if (context_.deadline.expired() || !arc_model_) {
    report.skipped_for_time = true;
    return report;
  }
  OsiClpSolverInterface distance_lp(*arc_model_);
  for (int t = 1; t <= f_.num_targets(); ++t) distance_lp.setObjCoeff(f_.y_column(t), 0.0);
  for (std::size_t a = 0; a < f_.arcs.size(); ++a) distance_lp.setObjCoeff(f_.x_column(static_cast<int>(a)), f_.arcs[a].length);
  // Scores are integers: >= best - 0.5 is the same as = best.
  distance_lp.addRow(score_row(f_), static_cast<double>(state_.incumbent_score) - 0.5, COIN_DBL_MAX);
  in_distance_phase_ = true;
  PhaseSetup setup = phase_setup();
  setup.start = &state_.incumbent;
  setup.start_objective = distance_of(f_, state_.incumbent.data());
  setup.cutoff_increment = kDistanceCutoffIncrement;
  report.phase = solve_phase(distance_lp, setup);
  PhaseOutcome& phase = report.phase;
  if (!phase.best.empty() && score_of(f_, phase.best) == state_.incumbent_score &&
      distance_of(f_, phase.best.data()) <= distance_of(f_, state_.incumbent.data())) {
    state_.incumbent = phase.best;
  }
  // The distance bound stays valid beside CBC's (often far weaker) one: report the better.
  if (!phase.proven && std::isfinite(state_.distance_lower)) phase.bound = std::max(phase.bound, state_.distance_lower);
  return report;
}

// The keys both models write about the proof (docs/mip.md, "Details").
struct ProofDetails {
  Score bound = 0;
  Score final_score = 0;
  nlohmann::json cuts;
  long long separation_calls = 0;
  long long rejected_incumbents = 0;
  const PhaseOutcome* score = nullptr;
  const PhaseOutcome* distance = nullptr;
  bool score_proven = false;
  bool distance_skipped = false;
  const char* distance_method = "branch-and-cut";
  bool repaired = false;
};

void write_proof_details(nlohmann::json& details, const ProofDetails& proof, const SolverStats& stats) {
  details["bound"] = proof.bound;
  details["optimal"] = stats.optimal;
  details["gap"] = proof.bound > 0 ? static_cast<double>(proof.bound - proof.final_score) / static_cast<double>(proof.bound) : 0.0;
  details["nodes"] = stats.iterations;
  details["cuts"] = proof.cuts;
  details["separation_calls"] = proof.separation_calls;
  details["rejected_incumbents"] = proof.rejected_incumbents;
  details["root_lp_bound"] =
      std::isfinite(proof.score->root_lp) ? nlohmann::json(-proof.score->root_lp) : nlohmann::json(nullptr);
  details["phase"] = {{"score", phase_json(*proof.score, -1.0)}, {"distance", phase_json(*proof.distance, 1.0)}};
  details["phase"]["score"]["proven"] = proof.score_proven;
  details["phase"]["distance"]["skipped_for_time"] = proof.distance_skipped;
  details["phase"]["distance"]["method"] = proof.distance_method;
  if (proof.repaired) details["repaired"] = true;
}

// One UAV on a symmetric closed tour: the orienteering edge model (orienteering.h) replaces the
// route stages and the arc model in both phases (docs/mip.md, "The orienteering model"). Its
// length budget is exact for one route, and its LP has ~K rows where the arc model's has ~2 arcs.
class OrienteeringPath {
 public:
  OrienteeringPath(const TopFormulation& formulation, const Instance& instance, const MipParams& params,
                   SolveContext& context)
      : f_(formulation), instance_(instance), params_(params), context_(context),
        model_(mip::build_orienteering_model(formulation)), lp_(mip::build_orienteering_lp(model_)),
        counters_(std::make_shared<mip::OrienteeringCounters>()) {
    for (int t = 1; t <= f_.num_targets(); ++t) {
      reachable_score_ += f_.score[static_cast<std::size_t>(t)];
      granularity_ = std::gcd(granularity_, f_.score[static_cast<std::size_t>(t)]);
    }
    if (granularity_ <= 0) granularity_ = 1;
  }

  void start_from(const Solution& solution) {
    const auto routes = mip::local_routes(f_, instance_, solution);
    if (routes.size() == 1 && mip::encode_orienteering_route(model_, routes.front(), incumbent_)) {
      incumbent_score_ = score_of(incumbent_.data());
    } else {
      incumbent_.clear();
    }
  }

  // Phase 1: the most score, capped by every reachable target's.
  void score_phase() {
    // Our own root cut loop first: its bound stands even when the deadline later voids CBC's.
    const auto started = std::chrono::steady_clock::now();
    root_ = mip::run_root_cut_loop(lp_, model_, instance_, context_.deadline, *counters_);
    root_time_s_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    const bool root_proves = !incumbent_.empty() && std::isfinite(root_.bound) &&
                             round_score_bound(-root_.bound, granularity_) <= incumbent_score_;
    mip::OrienteeringPhaseSetup setup = setup_for(false);
    if (!incumbent_.empty()) {
      setup.start = &incumbent_;
      setup.start_objective = -static_cast<double>(incumbent_score_);
    }
    // When the root's bound already rounds down to the start, CBC has nothing left to prove.
    if (!root_proves) score_ = mip::solve_orienteering_phase(lp_, setup);
    // The LP CBC got holds the root's cuts: the plain relaxation is the loop's first pass.
    if (std::isfinite(root_.plain)) score_.root_lp = root_.plain;
    if (!score_.best.empty()) {
      incumbent_ = score_.best;
      incumbent_score_ = score_of(incumbent_.data());
    }
    score_bound_ = reachable_score_;
    if (std::isfinite(score_.bound)) {
      score_bound_ = std::min(score_bound_, round_score_bound(-score_.bound, granularity_));
    } else if (std::isfinite(score_.root_lp)) {
      // Stopped before CBC had a bound: the plain LP relaxation, solved to optimality, still is one.
      score_bound_ = std::min(score_bound_, round_score_bound(-score_.root_lp, granularity_));
    }
    if (std::isfinite(root_.bound)) score_bound_ = std::min(score_bound_, round_score_bound(-root_.bound, granularity_));
    score_bound_ = std::max(score_bound_, incumbent_score_);
    score_proven_ = score_.proven || incumbent_score_ == score_bound_;
  }

  // Phase 2: the shortest route at the proven score.
  void distance_phase() {
    if (!params_.distance_phase || !score_proven_ || incumbent_.empty()) return;
    if (context_.deadline.expired()) {
      distance_skipped_ = true;
      return;
    }
    OsiClpSolverInterface distance_lp(lp_);
    CoinPackedVector score_row_y;
    for (int t = 1; t <= f_.num_targets(); ++t) {
      distance_lp.setObjCoeff(model_.y_column(t), 0.0);
      score_row_y.insert(model_.y_column(t), static_cast<double>(f_.score[static_cast<std::size_t>(t)]));
    }
    for (std::size_t e = 0; e < model_.edges.size(); ++e) distance_lp.setObjCoeff(model_.x_column(static_cast<int>(e)), model_.edges[e].length);
    // Scores are integers: >= best - 0.5 is the same as = best.
    distance_lp.addRow(score_row_y, static_cast<double>(incumbent_score_) - 0.5, COIN_DBL_MAX);
    mip::OrienteeringPhaseSetup setup = setup_for(true);
    setup.start = &incumbent_;
    setup.start_objective = length_of(incumbent_.data());
    setup.cutoff_increment = kDistanceCutoffIncrement;
    distance_ = mip::solve_orienteering_phase(distance_lp, setup);
    if (!distance_.best.empty() && score_of(distance_.best.data()) == incumbent_score_ &&
        length_of(distance_.best.data()) <= length_of(incumbent_.data())) {
      incumbent_ = distance_.best;
    }
  }

  Solution solution() const {
    if (incumbent_.empty()) return Solution{};
    return mip::global_routes(f_, {mip::decode_orienteering_route(model_, incumbent_.data())});
  }
  Score score_bound() const { return score_bound_; }
  bool score_proven() const { return score_proven_; }
  const PhaseOutcome& score() const { return score_; }
  const PhaseOutcome& distance() const { return distance_; }
  bool distance_skipped() const { return distance_skipped_; }

  void write_details(nlohmann::json& details, const SolverStats& stats, Score final_score, bool repaired) const {
    const mip::OrienteeringCounters& counters = *counters_;
    details["orienteering"] = {{"edges", model_.edges.size()},
                               {"root_bound", std::isfinite(root_.bound) ? nlohmann::json(-root_.bound) : nlohmann::json(nullptr)},
                               {"root_passes", root_.passes},
                               {"root_rows", root_.rows_added},
                               {"root_time_s", root_time_s_}};
    ProofDetails proof;
    proof.bound = score_bound_;
    proof.final_score = final_score;
    proof.cuts = {{"connectivity", counters.subtour},
                  {"incompatibility", counters.clique},
                  {"infeasible_path", counters.infeasible_route},
                  {"logical", counters.logical}};
    proof.separation_calls = counters.calls;
    proof.rejected_incumbents = counters.rejected_incumbents;
    proof.score = &score_;
    proof.distance = &distance_;
    proof.score_proven = score_proven_;
    proof.distance_skipped = distance_skipped_;
    proof.repaired = repaired;
    write_proof_details(details, proof, stats);
  }

 private:
  Score score_of(const double* values) const {
    Score score = 0;
    for (int t = 1; t <= f_.num_targets(); ++t) {
      if (values[model_.y_column(t)] > 0.5) score += f_.score[static_cast<std::size_t>(t)];
    }
    return score;
  }
  Distance length_of(const double* values) const {
    Distance length = 0.0;
    for (std::size_t e = 0; e < model_.edges.size(); ++e) length += std::round(values[model_.x_column(static_cast<int>(e))]) * model_.edges[e].length;
    return length;
  }
  mip::OrienteeringPhaseSetup setup_for(bool distance) {
    mip::OrienteeringPhaseSetup setup;
    setup.model = &model_;
    setup.instance = &instance_;
    setup.deadline = &context_.deadline;
    setup.log = params_.log;
    setup.counters = counters_;
    if (context_.progress) {
      setup.report = [this, distance](const CbcModel& model) {
        Progress progress;
        progress.stage = distance ? "distance orienteering" : "score orienteering";
        progress.iteration = model.getNodeCount();
        if (model.bestSolution() != nullptr) {
          progress.best_score = score_of(model.bestSolution());
          progress.best_distance = length_of(model.bestSolution());
        }
        progress.bound = distance ? static_cast<double>(incumbent_score_)
                                  : static_cast<double>(std::min(reachable_score_, round_score_bound(-model.getBestPossibleObjValue(), granularity_)));
        context_.progress(progress);
      };
    }
    return setup;
  }

  const TopFormulation& f_;
  const Instance& instance_;
  const MipParams& params_;
  SolveContext& context_;
  mip::OrienteeringModel model_;
  OsiClpSolverInterface lp_;
  std::shared_ptr<mip::OrienteeringCounters> counters_;
  Score reachable_score_ = 0;
  Score granularity_ = 0;
  std::vector<double> incumbent_;
  Score incumbent_score_ = 0;
  mip::RootCuts root_;
  double root_time_s_ = 0.0;
  PhaseOutcome score_;
  PhaseOutcome distance_;
  Score score_bound_ = 0;
  bool score_proven_ = false;
  bool distance_skipped_ = false;
};

// The details of a solve that got through preprocessing with targets to visit: every key written
// here is listed in mip_solver.h and docs/mip.md.
// A route stage that improved on the warm start takes its place in `warm_start`.
void write_better_start(nlohmann::json& details, const char* source, const std::optional<Objective>& better) {
  if (!better) return;
  details["warm_start"]["source"] = source;
  details["warm_start"]["score"] = better->score;
  details["warm_start"]["distance"] = better->distance;
}

void write_details(nlohmann::json& details, const StageReports& reports, const ProofState& state,
                   const mip::CutCounters& counters, const SolverStats& stats, Score final_score, bool repaired) {
  if (reports.warm_start) {
    const WarmStartReport& warm = *reports.warm_start;
    details["warm_start"] = {{"source", warm.source}, {"score", warm.value.score}, {"distance", warm.value.distance}};
  }
  if (reports.score_column_generation) {
    details["route_bound"] = reports.score_column_generation->bound.to_json();
    // Tests watch this flag.
    if (reports.score_column_generation->below_start) details["route_bound_below_start"] = true;
  }
  if (reports.fleet_edge_bound) {
    const FleetEdgeBoundReport& edge = *reports.fleet_edge_bound;
    details["fleet_edge_bound"] = edge.bound.to_json();
    details["fleet_edge_bound"]["cap_before"] = edge.cap_before;
    // Tests watch this flag.
    if (edge.below_start) details["fleet_edge_bound_below_start"] = true;
  }
  if (reports.score_enumeration) {
    details["route_enumeration"] = reports.score_enumeration->packing.to_json();
    write_better_start(details, "route-enumeration", reports.score_enumeration->better_start);
  }
  if (reports.score_branching) {
    details["branch_and_price"] = reports.score_branching->branching.to_json();
    write_better_start(details, "branch-and-price", reports.score_branching->better_start);
  }
  details["route_bound_cap"] = state.score_cap;
  if (reports.distance_column_generation) {
    details["distance_route_bound"] = reports.distance_column_generation->bound.to_json();
  }
  if (const auto& enumeration = reports.distance_enumeration) {
    if (enumeration->converged) details["route_bound_distance_phase"] = enumeration->converged->to_json();
    details[enumeration->from_distance_bound ? "distance_bound_enumeration" : "distance_enumeration"] =
        enumeration->packing.to_json();
  }
  ProofDetails proof;
  proof.bound = state.score_bound;
  proof.final_score = final_score;
  proof.cuts = {{"connectivity", counters.connectivity},
                {"incompatibility", counters.incompatibility},
                {"infeasible_path", counters.infeasible_path}};
  proof.separation_calls = counters.calls;
  proof.rejected_incumbents = counters.rejected_incumbents;
  proof.score = &reports.score_branch_and_cut.phase;
  proof.distance = state.distance_by_routes ? &*state.distance_by_routes : &reports.distance_branch_and_cut.phase;
  proof.score_proven = state.score_proven;
  proof.distance_skipped = reports.distance_branch_and_cut.skipped_for_time;
  proof.distance_method = state.distance_method;
  proof.repaired = repaired;
  write_proof_details(details, proof, stats);
}

class MipSolver final : public Solver {
 public:
  MipSolver(MipParams params, WarmStartHeuristic heuristic) : params_(std::move(params)), heuristic_(std::move(heuristic)) {}
  std::string name() const override { return "mip"; }
  nlohmann::json parameters() const override { return params_.to_json(); }
  SolveResult solve(const Instance& instance, SolveContext& context) override;

 private:
  MipParams params_;
  WarmStartHeuristic heuristic_;
};

SolveResult MipSolver::solve(const Instance& instance, SolveContext& context) {
  mip::check_mip_memory(instance);  // before anything is built
  SolveResult result;
  nlohmann::json& details = result.stats.details;
  StepTimes steps(context.deadline);
  const TopFormulation formulation = mip::build_formulation(instance, context.deadline);
  steps.done("preprocessing");
  if (formulation.cut_short) {
    // No model to solve before the deadline: the nearest-neighbour routes, and the bound every
    // routable target gives (valid on any matrix); when the shortest paths that takes do not end
    // within kCutShortBoundGrace_s (O(n²) on a matrix that may break the triangle inequality), the
    // score of every target, so that the run still ends on time.
    result.solution = without_empty_routes(nearest_neighbour_routes(instance));
    const Deadline grace(kCutShortBoundGrace_s);
    result.stats.bound = static_cast<double>(routable_score(instance, grace).value_or(instance.total_score()));
    result.stats.interrupted = true;
    details["step_times_s"] = steps.json();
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

  if (formulation.num_targets() == 0) {
    // Nothing is reachable: staying at the base is optimal in both phases.
    result.stats.optimal = true;
    result.stats.bound = 0.0;
    details["step_times_s"] = steps.json();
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

  // The stages, in order; each may leave the rest less to prove.
  ProofPipeline pipeline(formulation, instance, params_, heuristic_, context);
  StageReports reports;
  reports.warm_start = pipeline.warm_start();
  if (params_.orienteering_model && mip::orienteering_model_applies(formulation, instance)) {
    steps.done("warm_start_and_route_bound");
    OrienteeringPath orienteering(formulation, instance, params_, context);
    if (reports.warm_start) orienteering.start_from(reports.warm_start->solution);
    steps.done("lp_build");
    orienteering.score_phase();
    steps.done("score_phase");
    orienteering.distance_phase();
    steps.done("distance_phase");
    Solution solution = orienteering.solution();
    const bool repaired = repair_ranges(instance, solution);
    result.solution = without_empty_routes(std::move(solution));
    const Score final_score = objective(instance, result.solution).score;
    result.stats.optimal = orienteering.score_proven() && !repaired && final_score == orienteering.score_bound();
    result.stats.bound = static_cast<double>(orienteering.score_bound());
    result.stats.iterations = orienteering.score().nodes + orienteering.distance().nodes;
    result.stats.interrupted = orienteering.score().stopped || orienteering.distance().stopped || orienteering.distance_skipped();
    details["step_times_s"] = steps.json();
    if (reports.warm_start) {
      details["warm_start"] = {{"source", reports.warm_start->source},
                               {"score", reports.warm_start->value.score},
                               {"distance", reports.warm_start->value.distance}};
    }
    orienteering.write_details(details, result.stats, final_score, repaired);
    result.stats.time_s = context.deadline.elapsed_s();
    return result;
  }
  reports.score_column_generation = pipeline.score_column_generation(reports.warm_start);
  reports.fleet_edge_bound = pipeline.fleet_edge_bound();
  reports.score_enumeration = pipeline.score_enumeration();
  reports.score_branching = pipeline.score_branching();
  steps.done("warm_start_and_route_bound");
  pipeline.build_arc_model();
  steps.done("lp_build");
  reports.score_branch_and_cut = pipeline.score_branch_and_cut();
  steps.done("score_phase");
  reports.distance_column_generation = pipeline.distance_column_generation();
  reports.distance_enumeration = pipeline.distance_enumeration(reports.distance_column_generation);
  reports.distance_branch_and_cut = pipeline.distance_branch_and_cut();
  steps.done("distance_phase");

  const ProofState& state = pipeline.state();
  Solution solution = state.incumbent.empty() ? Solution{} : mip::decode_solution(formulation, state.incumbent.data());
  const bool repaired = repair_ranges(instance, solution);
  result.solution = without_empty_routes(std::move(solution));
  const Score final_score = objective(instance, result.solution).score;
  const PhaseOutcome& score_phase = reports.score_branch_and_cut.phase;
  const PhaseOutcome& distance_phase =
      state.distance_by_routes ? *state.distance_by_routes : reports.distance_branch_and_cut.phase;
  result.stats.optimal = state.score_proven && !repaired && final_score == state.score_bound;
  result.stats.bound = static_cast<double>(state.score_bound);
  result.stats.iterations = score_phase.nodes + distance_phase.nodes;
  result.stats.interrupted =
      score_phase.stopped || distance_phase.stopped || reports.distance_branch_and_cut.skipped_for_time;
  details["step_times_s"] = steps.json();
  write_details(details, reports, state, pipeline.counters(), result.stats, final_score, repaired);
  result.stats.time_s = context.deadline.elapsed_s();
  return result;
}

}  // namespace

std::unique_ptr<Solver> make_mip_solver(const MipParams& params, WarmStartHeuristic heuristic) {
  params.validate();
  return std::make_unique<MipSolver>(params, std::move(heuristic));
}

}  // namespace uavcover
