#include "solvers/mmas/mmas_params.h"

#include <stdexcept>

namespace uavcover {

// The names live in the declaration (MmasParams::parameters()); these read them from there.
std::string to_string(MmasPheromoneUpdate value) { return param::choice_name(&MmasParams::pheromone_update, value); }
std::string to_string(MmasTauMinSchedule value) { return param::choice_name(&MmasParams::tau_min_schedule, value); }
std::string to_string(MmasTauMaxRule value) { return param::choice_name(&MmasParams::tau_max_rule, value); }
std::string to_string(MmasTrails value) { return param::choice_name(&MmasParams::trails, value); }
std::string to_string(MmasHeuristic value) { return param::choice_name(&MmasParams::heuristic, value); }
std::string to_string(MmasDeposit value) { return param::choice_name(&MmasParams::deposit, value); }

MmasPheromoneUpdate parse_mmas_pheromone_update(std::string_view text) { return param::parse_choice(&MmasParams::pheromone_update, text); }
MmasTauMinSchedule parse_mmas_tau_min_schedule(std::string_view text) { return param::parse_choice(&MmasParams::tau_min_schedule, text); }
MmasTauMaxRule parse_mmas_tau_max_rule(std::string_view text) { return param::parse_choice(&MmasParams::tau_max_rule, text); }
MmasTrails parse_mmas_trails(std::string_view text) { return param::parse_choice(&MmasParams::trails, text); }
MmasHeuristic parse_mmas_heuristic(std::string_view text) { return param::parse_choice(&MmasParams::heuristic, text); }
MmasDeposit parse_mmas_deposit(std::string_view text) { return param::parse_choice(&MmasParams::deposit, text); }

std::vector<std::string> mmas_pheromone_update_names() { return param::choice_names(&MmasParams::pheromone_update); }
std::vector<std::string> mmas_tau_min_schedule_names() { return param::choice_names(&MmasParams::tau_min_schedule); }
std::vector<std::string> mmas_tau_max_rule_names() { return param::choice_names(&MmasParams::tau_max_rule); }
std::vector<std::string> mmas_trails_names() { return param::choice_names(&MmasParams::trails); }
std::vector<std::string> mmas_heuristic_names() { return param::choice_names(&MmasParams::heuristic); }
std::vector<std::string> mmas_deposit_names() { return param::choice_names(&MmasParams::deposit); }

nlohmann::json MmasParams::to_json() const { return param::to_json(*this); }

void MmasParams::validate() const {
  param::validate_fields(*this);
  if (deposit == MmasDeposit::all_ants && pheromone_update == MmasPheromoneUpdate::every_ant) {
    throw std::invalid_argument(
        "--deposit all-ants deposits once per iteration; it cannot be combined with "
        "--pheromone-update every-ant (use --deposit own-route)");
  }
}

}  // namespace uavcover
