#pragma once
// What each fuzz target does with one input, shared by the libFuzzer programs (fuzz/*.cpp) and the
// regression test that replays tests/data/fuzz-regressions/ in the normal suite. A reader may refuse
// an input only with InputError (or std::invalid_argument for a broken model invariant); any other
// exception, a crash, a leak or undefined behaviour is a finding.
#include <cmath>
#include <stdexcept>
#include <string>
#include <string_view>

#include "instances/chao_reader.h"
#include "instances/input_error.h"
#include "instances/text_input.h"
#include "instances/tsplib_reader.h"
#include "validation/solution_file.h"

namespace uavcover::fuzz {

// Properties every instance a reader accepts must have; a violation aborts (a finding).
inline void check_accepted(const Instance& instance) {
  if (instance.num_nodes() < 2 || !instance_size_problem(instance.num_nodes(), instance.explicit_distances()).empty()) std::abort();
  if (!std::isfinite(instance.critical_distance()) || instance.total_score() > kMaxTotalScore) std::abort();
  for (NodeIndex i = 0; i < instance.num_nodes(); ++i) {
    for (NodeIndex j = 0; j < instance.num_nodes(); ++j) {
      if (!std::isfinite(instance.distance(i, j)) || instance.distance(i, j) < 0.0) std::abort();
    }
  }
}

// The reader's own path from bytes (read_text_file's text check, then the format's reader).
template <typename Read>
void read_instance_bytes(std::string_view bytes, Read read) {
  const std::string file = "fuzz-input";
  try {
    text::check_is_text(bytes, file);
    check_accepted(read(bytes, file).instance);
  } catch (const InputError&) {
  } catch (const std::invalid_argument&) {
  }
}

inline void fuzz_tsplib(std::string_view bytes) {
  for (const bool rounded : {false, true}) {
    read_instance_bytes(bytes, [&](std::string_view content, const std::string& file) {
      return read_tsplib(content, file, "fuzz", std::nullopt, rounded);
    });
  }
}

inline void fuzz_chao(std::string_view bytes) {
  read_instance_bytes(bytes, [](std::string_view content, const std::string& file) {
    return read_chao(content, file, "fuzz");
  });
}

// A solution file, parsed and then checked against a small fixed instance whose source ids are
// 1..5, so that accepted files also go through to_claimed and the validator.
inline void fuzz_solution_file(std::string_view bytes) {
  static const Instance instance = [] {
    InstanceBuilder builder;
    builder.name("fuzz").add_node(1, {0, 0}, 0);
    builder.add_node(2, {1, 0}, 1).add_node(3, {2, 1}, 2).add_node(4, {0, 3}, 3).add_node(5, {-1, -1}, 4);
    builder.add_node(1, {0, 0}, 0).fleet(2, 8.0);
    return builder.build();
  }();
  try {
    const SolutionFile file = parse_solution_json(std::string(bytes), "fuzz-input");
    const ValidationReport report = validate_solution_file(instance, file);
    if (report.score > instance.total_score() || report.covered > instance.num_targets()) std::abort();
  } catch (const InputError&) {
  }
}

}  // namespace uavcover::fuzz
