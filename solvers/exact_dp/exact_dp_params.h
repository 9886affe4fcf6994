#pragma once
// Parameters of the exact subset dynamic program (tiny instances only).
#include <nlohmann/json.hpp>

#include "solvers/parameters.h"

namespace uavcover {

struct ExactDpParams {
  // Refuse instances with more reachable targets: time is O(2^n n^2 + m 3^n), memory O(2^n n).
  int max_targets = 16;

  // The largest max_targets accepted (3^18 packing steps per UAV already take seconds).
  static constexpr int kMaxTargetsLimit = 18;

  static constexpr param::SetInfo kParameterSet{"exact-dp", "exact-dp", param::Naming::key};
  static auto parameters() {
    using P = ExactDpParams;
    return std::tuple{
        param::declare("max_targets", &P::max_targets)
            .with_flag("--dp-max-targets")
            .with_help("refuse instances with more reachable targets")
            .at_least(0)
            .at_most(kMaxTargetsLimit),
    };
  }

  nlohmann::json to_json() const { return param::to_json(*this); }
  // Throws std::invalid_argument naming max_targets when it is outside [0, kMaxTargetsLimit].
  void validate() const { param::validate_fields(*this); }
};

}  // namespace uavcover
