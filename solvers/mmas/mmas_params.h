#pragma once
// Parameters of the paper's Max-Min Ant System (Karakaya 2014, Table 2 defaults), and the choices
// for the gaps the paper leaves open (docs/mmas.md explains each one).
#include <string>
#include <string_view>
#include <vector>

#include <array>

#include <nlohmann/json.hpp>

#include "solvers/parameters.h"

namespace uavcover {

// When trails are updated (Eqs. 7-8). The text says once per iteration by the iteration-best ant;
// the pseudocode's loop nesting puts the update inside the ant loop.
enum class MmasPheromoneUpdate {
  iteration_best,  // "iteration-best": after all ants of an iteration (default, the text)
  every_ant,       // "every-ant": after each ant, by the best ant of the iteration so far
};

// The iteration count in Eq. 6, tau_min = (1 - rho)^(N / 10) * tau_max.
enum class MmasTauMinSchedule {
  total,    // "total": N = the configured number of iterations; tau_min stays fixed (default)
  current,  // "current": N = the current iteration number; tau_min falls as the run goes on
  updates,  // "updates": N = the pheromone updates done so far, this one included; tau_min falls
            // once per update (per ant under every-ant or own-route deposits)
};

// Which solutions deposit on their routes (Eq. 8's R_k).
enum class MmasDeposit {
  iteration_best,  // "iteration-best": the iteration-best (so far, under every-ant) (default)
  own_route,       // "own-route": every ant, one update (evaporation, its own deposit) per ant
  all_ants,        // "all-ants": one evaporation per iteration, then every ant deposits (Ant
                   // System); needs --pheromone-update iteration-best
};

// Which cost fixes tau_max = 1 / (rho * c) (Eqs. 2-4).
enum class MmasTauMaxRule {
  initial,  // "initial": the NN start's cost, fixed for the whole run (default, the paper)
  best,     // "best": the best-so-far cost, raised whenever a better solution is found
};

// Whether a trail belongs to an edge or to an arc.
enum class MmasTrails {
  symmetric,  // "symmetric": tau_ij = tau_ji, a deposit on i->j also lands on j->i (default)
  directed,   // "directed": every arc has its own trail
};

// The heuristic eta_ij of Eq. 1.
enum class MmasHeuristic {
  score_per_distance,  // "score-per-distance": s_j / d_ij; equals the paper's 1/d_ij when every
                       // target scores 1 (default)
  distance,            // "distance": 1 / d_ij whatever the scores
};

// The names of each choice, as written on the command line and in JSON.
inline constexpr std::array<param::EnumName<MmasPheromoneUpdate>, 2> kMmasPheromoneUpdateNames{{
    {MmasPheromoneUpdate::iteration_best, "iteration-best"},
    {MmasPheromoneUpdate::every_ant, "every-ant"},
}};
inline constexpr std::array<param::EnumName<MmasTauMinSchedule>, 3> kMmasTauMinScheduleNames{{
    {MmasTauMinSchedule::total, "total"},
    {MmasTauMinSchedule::current, "current"},
    {MmasTauMinSchedule::updates, "updates"},
}};
inline constexpr std::array<param::EnumName<MmasTauMaxRule>, 2> kMmasTauMaxRuleNames{{
    {MmasTauMaxRule::initial, "initial"},
    {MmasTauMaxRule::best, "best"},
}};
inline constexpr std::array<param::EnumName<MmasTrails>, 2> kMmasTrailsNames{{
    {MmasTrails::symmetric, "symmetric"},
    {MmasTrails::directed, "directed"},
}};
inline constexpr std::array<param::EnumName<MmasHeuristic>, 2> kMmasHeuristicNames{{
    {MmasHeuristic::score_per_distance, "score-per-distance"},
    {MmasHeuristic::distance, "distance"},
}};
inline constexpr std::array<param::EnumName<MmasDeposit>, 3> kMmasDepositNames{{
    {MmasDeposit::iteration_best, "iteration-best"},
    {MmasDeposit::own_route, "own-route"},
    {MmasDeposit::all_ants, "all-ants"},
}};

struct MmasParams {
  int ants = 151;         // --ants
  int iterations = 1000;  // --iterations
  double rho = 0.01;      // --rho: evaporation rate, in (0, 1)
  double alpha = 1.0;     // --alpha: pheromone exponent (Eq. 1 of the paper uses tau^1)
  double beta = 7.0;      // --beta: heuristic exponent
  MmasPheromoneUpdate pheromone_update = MmasPheromoneUpdate::iteration_best;  // --pheromone-update
  MmasTauMinSchedule tau_min_schedule = MmasTauMinSchedule::total;             // --tau-min-schedule
  MmasTauMaxRule tau_max_rule = MmasTauMaxRule::initial;                       // --tau-max-rule
  MmasTrails trails = MmasTrails::symmetric;                                   // --trails
  MmasHeuristic heuristic = MmasHeuristic::score_per_distance;                 // --heuristic
  MmasDeposit deposit = MmasDeposit::iteration_best;                           // --deposit
  // --cost-floor: the cost c = 1 - score_visited / score_all (Eq. 5) is 0 when everything is
  // covered, which would make 1/c and tau_max infinite. c is raised to at least
  // cost_floor / score_all, i.e. cost_floor targets' worth of cost; in (0, 1].
  double cost_floor = 0.5;

  // A larger --iterations (shared with mmas-ls, whose count is a long long) is taken as this, so
  // "--iterations 1e12 --time-limit 60" means "until the time limit" for both.
  static constexpr int kSharedIterationsCap = 1 << 30;

  static constexpr param::SetInfo kParameterSet{
      "mmas", "mmas (the paper's choices where it is silent, docs/mmas.md)", param::Naming::flag};
  static auto parameters() {
    using P = MmasParams;
    return std::tuple{
        param::declare("ants", &P::ants).with_flag("--ants").with_help("ants per iteration").at_least(1),
        param::declare("iterations", &P::iterations)
            .with_flag("--iterations")
            .with_help("iterations")
            .at_least(1)
            .capped_when_shared_at(kSharedIterationsCap),
        param::declare("rho", &P::rho).with_flag("--rho").with_help("evaporation rate").above(0.0).below(1.0),
        param::declare("alpha", &P::alpha).with_flag("--alpha").with_help("pheromone exponent").at_least(0.0),
        param::declare("beta", &P::beta).with_flag("--beta").with_help("heuristic exponent").at_least(0.0),
        param::declare("pheromone_update", &P::pheromone_update)
            .with_flag("--pheromone-update")
            .with_help("when trails are updated")
            .named(kMmasPheromoneUpdateNames),
        param::declare("tau_min_schedule", &P::tau_min_schedule)
            .with_flag("--tau-min-schedule")
            .with_help("iteration count of Eq. 6")
            .named(kMmasTauMinScheduleNames),
        param::declare("tau_max_rule", &P::tau_max_rule)
            .with_flag("--tau-max-rule")
            .with_help("cost that fixes tau_max")
            .named(kMmasTauMaxRuleNames),
        param::declare("trails", &P::trails)
            .with_flag("--trails")
            .with_help("trails per edge or per arc")
            .named(kMmasTrailsNames),
        param::declare("heuristic", &P::heuristic)
            .with_flag("--heuristic")
            .with_help("eta of Eq. 1")
            .named(kMmasHeuristicNames),
        param::declare("deposit", &P::deposit)
            .with_flag("--deposit")
            .with_help("which ants deposit (Eq. 8's R_k)")
            .named(kMmasDepositNames),
        param::declare("cost_floor", &P::cost_floor)
            .with_flag("--cost-floor")
            .with_help("floor of the cost c, in targets' worth")
            .above(0.0)
            .at_most(1.0),
    };
  }

  nlohmann::json to_json() const;
  // Throws std::invalid_argument with a message naming the parameter as the CLI spells it.
  void validate() const;
};

// Names as written on the command line and in JSON ("iteration-best", "every-ant", ...).
std::string to_string(MmasPheromoneUpdate value);
std::string to_string(MmasTauMinSchedule value);
std::string to_string(MmasTauMaxRule value);
std::string to_string(MmasTrails value);
std::string to_string(MmasHeuristic value);
std::string to_string(MmasDeposit value);

// The inverse of to_string; throws std::invalid_argument naming the option and its choices, e.g.
// "--trails must be one of symmetric, directed; got 'both'".
MmasPheromoneUpdate parse_mmas_pheromone_update(std::string_view text);
MmasTauMinSchedule parse_mmas_tau_min_schedule(std::string_view text);
MmasTauMaxRule parse_mmas_tau_max_rule(std::string_view text);
MmasTrails parse_mmas_trails(std::string_view text);
MmasHeuristic parse_mmas_heuristic(std::string_view text);
MmasDeposit parse_mmas_deposit(std::string_view text);

// The accepted names of each option, for help texts.
std::vector<std::string> mmas_pheromone_update_names();
std::vector<std::string> mmas_tau_min_schedule_names();
std::vector<std::string> mmas_tau_max_rule_names();
std::vector<std::string> mmas_trails_names();
std::vector<std::string> mmas_heuristic_names();
std::vector<std::string> mmas_deposit_names();

}  // namespace uavcover
