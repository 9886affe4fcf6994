#pragma once
// The paper's Nearest-Neighbour heuristic (Karakaya 2014, Sec. 3).
#include <array>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "solvers/parameters.h"
#include "solvers/solver.h"

namespace uavcover {

// How a UAV picks its next target (docs/cli.md, "nn").
enum class NnRule {
  // "nearest-reachable": the nearest unvisited target from which the end depot is still within
  // the remaining range (default).
  nearest_reachable,
  // "nearest-then-home": the paper read literally (Sec. 1 and Table 1's base_Reachable test): the
  // nearest unvisited target, and home as soon as that one is out of reach.
  nearest_then_home,
};

std::string to_string(NnRule rule);
// Throws std::invalid_argument naming --nn-rule and its choices.
NnRule parse_nn_rule(std::string_view text);
std::vector<std::string> nn_rule_names();

inline constexpr std::array<param::EnumName<NnRule>, 2> kNnRuleNames{{
    {NnRule::nearest_reachable, "nearest-reachable"},
    {NnRule::nearest_then_home, "nearest-then-home"},
}};

struct NnParams {
  NnRule rule = NnRule::nearest_reachable;

  static constexpr param::SetInfo kParameterSet{"nn", "nn", param::Naming::flag};
  static auto parameters() {
    return std::tuple{
        param::declare("rule", &NnParams::rule)
            .with_flag("--nn-rule")
            .with_help("how NN picks the next target")
            .named(kNnRuleNames),
    };
  }

  nlohmann::json to_json() const { return param::to_json(*this); }
  void validate() const { param::validate_fields(*this); }
};

// Each UAV in turn leaves the start depot and always flies to the nearest unvisited target from
// which it can still reach the end depot within its remaining range (under nearest-then-home: to
// the nearest unvisited target, if it can still get home from there); otherwise it flies to the
// end depot. Deterministic; ties go to the lower node index.
Solution nearest_neighbour_routes(const Instance& instance, NnRule rule = NnRule::nearest_reachable);

std::unique_ptr<Solver> make_nn_solver(const NnParams& params);

}  // namespace uavcover
