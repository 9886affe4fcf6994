#pragma once
// The paper's Nearest-Neighbour heuristic (Karakaya 2014, Sec. 3).
#include <array>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "solvers/neighbour_lists.h"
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
// Above kNnListTargets targets each step first scans the current node's kNnListLength nearest
// targets (NeighbourLists) and scans all targets only when none of those is acceptable: the same
// routes, in O(n log n + steps * k) instead of O(steps * n) when the lists serve.
Solution nearest_neighbour_routes(const Instance& instance, NnRule rule = NnRule::nearest_reachable);
// The same with the given lists, or the full scan at every step with nullptr (tests, benchmarks).
Solution nearest_neighbour_routes(const Instance& instance, NnRule rule, const NeighbourLists* neighbours);

inline constexpr int kNnListTargets = 2000;
inline constexpr int kNnListLength = 32;

std::unique_ptr<Solver> make_nn_solver(const NnParams& params);

}  // namespace uavcover
