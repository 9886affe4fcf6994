#pragma once
// Command-line options shared by several commands, defined once here (not in main) so every
// command spells them the same way.
#include <functional>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <CLI/CLI.hpp>

#include "experiments/run.h"
#include "instances/loader.h"
#include "reports/output_paths.h"
#include "solvers/options.h"

namespace uavcover::cli {

// Where the instance comes from and how it is read: --data-dir --base --tsplib-distances
// --subsample --subsample-seed, and optionally the fleet (--uavs --range).
struct InstanceArgs {
  std::string instance;
  std::string data_dir;
  long long base = 0;
  bool tsplib_distances = false;
  DistanceConvention distances = DistanceConvention::real;
  int subsample = -1;
  Seed subsample_seed = 1;
  int uavs = 0;
  std::string range;

  CLI::Option* base_option = nullptr;
  CLI::Option* subsample_option = nullptr;
  CLI::Option* uavs_option = nullptr;
  CLI::Option* range_option = nullptr;

  LoadOptions load_options() const;  // reads the fleet only where it was given
};

void add_instance_argument(CLI::App& command, InstanceArgs& args);
void add_data_options(CLI::App& command, InstanceArgs& args);
void add_fleet_options(CLI::App& command, InstanceArgs& args);

// Solver parameters, bound from each solver's declaration (solvers/parameters.h). A flag only one
// solver declares writes straight into `options`; a flag several declare (--ants --iterations --rho
// --alpha --beta for mmas and mmas-ls) is kept apart and given to the solvers a command runs, so
// each keeps its own default when the flag is not given.
struct SolverParameterArgs {
  // Gives a shared flag's text to one solver's parameters.
  struct SharedFlagOwner {
    std::string solver;
    std::function<void(SolverOptions&, const std::string&)> apply;
  };
  struct SharedFlag {
    std::string flag;
    std::vector<SharedFlagOwner> owners;
    std::optional<std::string> text;  // as given on the command line
  };

  SolverOptions options;
  std::vector<SharedFlag> shared;

  // `options` with the shared flags given applied to `solvers` (registry names).
  SolverOptions resolve(std::initializer_list<std::string_view> solvers) const;
};

void add_solver_parameter_options(CLI::App& command, SolverParameterArgs& args);

// Which solver, its seed and budget, and its parameters.
struct SolverArgs {
  std::string solver = "nn";
  Seed seed = 1;
  double time_limit_s = 0.0;
  int threads = 1;
  SolverParameterArgs parameters;

  // The parameters, shared ant-colony options applied to the chosen solver.
  SolverOptions options() const { return parameters.resolve({solver}); }
};

void add_run_options(CLI::App& command, SolverArgs& args, bool with_solver_choice = true);

// The instance file as an input that no output may overwrite; none for a generated (gen:) name,
// which has no file.
std::vector<NamedPath> instance_inputs(const std::string& spec, const std::string& data_dir);

}  // namespace uavcover::cli
