#include "cli/options.h"

#include <algorithm>
#include <limits>
#include <map>
#include <type_traits>

#include "cli/number_option.h"
#include "instances/generator.h"
#include "solvers/registry.h"

namespace uavcover::cli {
namespace {

constexpr int kMaxInt = std::numeric_limits<int>::max();

}  // namespace

LoadOptions InstanceArgs::load_options() const {
  LoadOptions load;
  load.data_dir = data_dir;
  if (base_option != nullptr && base_option->count() > 0) load.base = base;
  load.tsplib_distances = tsplib_distances;
  load.distances = distances;
  if (subsample_option != nullptr && subsample_option->count() > 0) load.subsample = subsample;
  load.subsample_seed = subsample_seed;
  if (uavs_option != nullptr && uavs_option->count() > 0) load.uavs = uavs;
  if (range_option != nullptr && range_option->count() > 0) load.range = range;
  return load;
}

void add_instance_argument(CLI::App& command, InstanceArgs& args) {
  command.add_option("instance", args.instance,
                     "instance file, or a name such as ch150 or p4.2.a found on the data search path")
      ->required();
}

void add_data_options(CLI::App& command, InstanceArgs& args) {
  command.add_option("--data-dir", args.data_dir,
                     "first place to look for named instances (then $UAVCOVER_DATA, ../shared/data)");
  args.base_option = add_number_option(command, "--base", args.base, "TSPLIB node id of the base (default: 1)");
  command.add_flag("--tsplib-distances", args.tsplib_distances,
                   "use TSPLIB's rounded integer distances instead of real ones (= --distances tsplib)");
  command.add_option_function<std::string>(
      "--distances", [&args](const std::string& v) { args.distances = parse_distance_convention(v); },
      "distances from coordinates: real (default), nint, floor, ceil, tsplib");
  args.subsample_option = add_number_option(command, "--subsample", args.subsample,
                                            "keep the base and K targets drawn at random", 0, kMaxInt);
  add_number_option(command, "--subsample-seed", args.subsample_seed, "seed of the subsample (default: 1)");
}

void add_fleet_options(CLI::App& command, InstanceArgs& args) {
  args.uavs_option = add_number_option(command, "--uavs,-m", args.uavs,
                                       "number of UAVs (required for TSPLIB; Chao files give m)", 1, kMaxInt);
  args.range_option = command.add_option(
      "--range,-r", args.range,
      "flight range: a number, or a multiple of CD (round trip to the farthest target): CD, 0.5CD, 2CD");
}

void add_run_options(CLI::App& command, SolverArgs& args, bool with_solver_choice) {
  if (with_solver_choice) {
    std::string names;
    for (const auto& name : solver_names()) names += (names.empty() ? "" : ", ") + name;
    command.add_option("--solver,-s", args.solver, "solver: " + names)->capture_default_str();
  }
  add_number_option(command, "--seed", args.seed, "random seed (same seed, same result)", Seed{0},
                    std::numeric_limits<Seed>::max(), true);
  add_number_option(command, "--time-limit", args.time_limit_s, "wall-clock limit in seconds (0: none)", 0.0,
                    kMaxTimeLimitSeconds);
  add_number_option(command, "--threads", args.threads, "worker threads (the result does not depend on it)", 1,
                    kMaxInt, true);
  add_solver_parameter_options(command, args.parameters);
}

SolverOptions SolverParameterArgs::resolve(std::initializer_list<std::string_view> solvers) const {
  SolverOptions resolved = options;
  for (const SharedFlag& flag : shared) {
    if (!flag.text) continue;
    for (const SharedFlagOwner& owner : flag.owners) {
      if (std::find(solvers.begin(), solvers.end(), owner.solver) != solvers.end()) owner.apply(resolved, *flag.text);
    }
  }
  return resolved;
}

namespace {

// A parameter's help on the command line: its help, then its range and what 0 means ("candidate
// list size (>= 1)"), or its choices.
template <typename Field>
std::string option_help(const Field& field) {
  std::vector<std::string> notes;
  if (const std::string range = param::range_text(field); !range.empty()) notes.push_back(range);
  if (field.zero_means != nullptr) notes.push_back(std::string("0: ") + field.zero_means);
  if (const auto choices = param::choices_of(field); !choices.empty()) notes.push_back(param::join(choices));
  return std::string(field.help) + (notes.empty() ? "" : " (" + param::join(notes, "; ") + ")");
}

// The default as --help shows it.
template <typename Field, typename T>
std::string default_text(const Field& field, const T& value) {
  if constexpr (std::is_enum_v<T>) {
    return param::name_of(field.names, value).value_or("unknown");
  } else if constexpr (std::is_floating_point_v<T>) {
    return shown_number(static_cast<double>(value));
  } else if constexpr (std::is_same_v<T, std::string>) {
    return value;
  } else {
    return shown_number(static_cast<long long>(value));
  }
}

// Refuses `value` when the declaration does, with the same message as validate().
template <typename Field, typename T>
void check_declared(const Field& field, const T& value) {
  const std::string problem = param::violation(field, value, param::label(field));
  if (!problem.empty()) throw CLI::ValidationError(problem);
}

// The flag of a field only one solver declares: it writes into that solver's parameters and is
// checked against the declaration as soon as it is read.
template <typename Params, typename Field>
void add_parameter_option(CLI::App& group, Params& params, const Field& field) {
  using T = typename Field::Value;
  T& target = params.*field.member;
  const std::string help = option_help(field);
  if constexpr (std::is_same_v<T, bool>) {
    // A flag switches a default off ("--no-route-bound") or on ("--cbc-cuts").
    group.add_flag((target ? "!" : "") + std::string(field.flag), target, help);
  } else if constexpr (std::is_enum_v<T> || std::is_same_v<T, std::string>) {
    group
        .add_option_function<std::string>(
            field.flag,
            [&target, field](const std::string& text) {
              if constexpr (std::is_enum_v<T>) {
                try {
                  target = param::parse_name(field.names, text, param::label(field));
                } catch (const std::invalid_argument& error) {
                  throw CLI::ValidationError(error.what());
                }
              } else {
                check_declared(field, text);
                target = text;
              }
            },
            help)
        ->default_str(default_text(field, target));
  } else {
    add_number_option_function<T>(
        group, field.flag,
        [&target, field](T value) {
          check_declared(field, value);
          target = value;
        },
        help)
        ->default_str(default_text(field, target));
  }
}

// A number for `field` from the text of a shared flag: integers saturate at the field's type and
// its declared cap (mmas takes --iterations above 2^30 as 2^30); the solver's validate() judges
// the rest.
template <typename Field>
typename Field::Value shared_value(const Field& field, const std::string& text) {
  using T = typename Field::Value;
  if constexpr (std::is_floating_point_v<T>) {
    return parse_number<double>(text, field.flag, std::numeric_limits<double>::lowest(),
                                std::numeric_limits<double>::max());
  } else {
    const long long value = parse_number<long long>(text, field.flag, std::numeric_limits<long long>::lowest(),
                                                    std::numeric_limits<long long>::max());
    long long highest = std::numeric_limits<T>::max();
    if (field.shared_cap) highest = std::min<long long>(highest, *field.shared_cap);
    return static_cast<T>(std::clamp<long long>(value, std::numeric_limits<T>::lowest(), highest));
  }
}

// How many solvers declare each flag.
std::map<std::string, int> flag_owner_counts() {
  std::map<std::string, int> counts;
  for_each_parameter_set([&](auto set) {
    using Params = typename std::decay_t<decltype(SolverOptions{}.*set)>;
    param::for_each_field<Params>([&](const auto& field) {
      if (*field.flag != '\0') ++counts[field.flag];
    });
  });
  return counts;
}

}  // namespace

void add_solver_parameter_options(CLI::App& command, SolverParameterArgs& args) {
  const std::map<std::string, int> owners = flag_owner_counts();
  const SolverOptions defaults;

  // Shared flags first, in their own group: one option, a help listing each solver's default.
  std::vector<std::string> shared_solvers;
  std::map<std::string, std::vector<std::string>> shared_defaults;  // "mmas 151"
  std::map<std::string, std::vector<std::pair<std::string, std::string>>> shared_ranges;  // solver, range
  for_each_parameter_set([&](auto set) {
    using Params = typename std::decay_t<decltype(SolverOptions{}.*set)>;
    const std::string solver = Params::kParameterSet.solver;
    param::for_each_field<Params>([&](const auto& field) {
      using T = typename std::decay_t<decltype(field)>::Value;
      if (*field.flag == '\0' || owners.at(field.flag) < 2) return;
      if constexpr (param::is_number_v<T>) {
        auto found = std::find_if(args.shared.begin(), args.shared.end(),
                                  [&](const auto& shared) { return shared.flag == field.flag; });
        if (found == args.shared.end()) {
          args.shared.push_back({field.flag, {}, std::nullopt});
          found = std::prev(args.shared.end());
        }
        found->owners.push_back({solver, [set, field](SolverOptions& options, const std::string& text) {
                                   (options.*set).*field.member = shared_value(field, text);
                                 }});
        const T value = defaults.*set.*field.member;
        std::string note = solver + " " + default_text(field, value);
        if (field.zero_means != nullptr && value == T{}) note += std::string(": ") + field.zero_means;
        shared_defaults[field.flag].push_back(note);
        shared_ranges[field.flag].push_back({solver, param::range_text(field)});
        if (std::find(shared_solvers.begin(), shared_solvers.end(), solver) == shared_solvers.end()) {
          shared_solvers.push_back(solver);
        }
      } else {
        throw std::logic_error(std::string("only numbers can share a flag: ") + field.flag);
      }
    });
  });
  if (!args.shared.empty()) {
    auto* group = command.add_option_group("shared by " + param::join(shared_solvers));
    for (std::size_t index = 0; index < args.shared.size(); ++index) {
      const std::string& flag = args.shared[index].flag;
      // The help of the first declaration; the text is parsed again per solver in resolve().
      std::string help;
      bool integral = true;
      bool wide = false;  // some solver holds it in a long long
      for_each_parameter_set([&](auto set) {
        using Params = typename std::decay_t<decltype(SolverOptions{}.*set)>;
        param::for_each_field<Params>([&](const auto& field) {
          using T = typename std::decay_t<decltype(field)>::Value;
          if (flag != field.flag) return;
          if (help.empty()) help = field.help;
          integral = integral && std::is_integral_v<T>;
          wide = wide || std::is_same_v<T, long long>;
        });
      });
      // "(mmas 151, mmas-ls 3; mmas >= 1, mmas-ls >= 0)", one range when the solvers agree.
      const auto& ranges = shared_ranges[flag];
      std::vector<std::string> range_notes;
      for (const auto& [solver, range] : ranges) range_notes.push_back(solver + " " + range);
      const bool same_range = std::all_of(ranges.begin(), ranges.end(),
                                          [&](const auto& entry) { return entry.second == ranges.front().second; });
      help += " (" + param::join(shared_defaults[flag]) + "; " +
              (same_range ? ranges.front().second : param::join(range_notes)) + ")";
      const auto store = [&args, index](const std::string& text) { args.shared[index].text = text; };
      if (integral && wide) {
        add_number_option_function<long long>(*group, flag, [store](long long value) { store(std::to_string(value)); },
                                              help);
      } else if (integral) {
        add_number_option_function<int>(*group, flag, [store](int value) { store(std::to_string(value)); }, help);
      } else {
        add_number_option_function<double>(*group, flag, [store](double value) { store(param::number_text(value)); },
                                           help);
      }
    }
  }

  for_each_parameter_set([&](auto set) {
    using Params = typename std::decay_t<decltype(SolverOptions{}.*set)>;
    Params& params = args.options.*set;
    CLI::App* group = nullptr;
    param::for_each_field<Params>([&](const auto& field) {
      if (*field.flag == '\0' || owners.at(field.flag) > 1) return;
      if (group == nullptr) group = command.add_option_group(Params::kParameterSet.heading);
      add_parameter_option(*group, params, field);
    });
  });
}

std::vector<NamedPath> instance_inputs(const std::string& spec, const std::string& data_dir) {
  if (is_generator_name(spec)) return {};
  return {{"instance", resolve_instance_path(spec, data_dir)}};
}

}  // namespace uavcover::cli
