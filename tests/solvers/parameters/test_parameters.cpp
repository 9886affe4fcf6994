// The parameter declarations (solvers/parameters.h): JSON, validation and names derived from them.
// The cases are generated from each struct's parameters(), so a new parameter is covered by adding it.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "solvers/options.h"

namespace uavcover {
namespace {

template <typename Params>
std::string rejection(const Params& params) {
  try {
    params.validate();
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "";
}

// Values just outside what `field` accepts: one per declared bound, NaN and infinity for reals,
// an unknown name for choices. Empty for a field that accepts every value of its type.
template <typename Field>
std::vector<typename Field::Value> values_outside(const Field& field) {
  using T = typename Field::Value;
  std::vector<T> outside;
  if constexpr (param::is_number_v<T>) {
    if (field.minimum) {
      if (field.minimum_open) outside.push_back(*field.minimum);
      else if constexpr (std::is_floating_point_v<T>) outside.push_back(std::nextafter(*field.minimum, -INFINITY));
      else if (*field.minimum > std::numeric_limits<T>::lowest()) outside.push_back(*field.minimum - 1);
    }
    if (field.maximum) {
      if (field.maximum_open) outside.push_back(*field.maximum);
      else if constexpr (std::is_floating_point_v<T>) outside.push_back(std::nextafter(*field.maximum, INFINITY));
      else if (*field.maximum < std::numeric_limits<T>::max()) outside.push_back(*field.maximum + 1);
    }
    if constexpr (std::is_floating_point_v<T>) {
      outside.push_back(std::numeric_limits<T>::quiet_NaN());
      outside.push_back(std::numeric_limits<T>::infinity());
    }
  } else if constexpr (std::is_enum_v<T>) {
    outside.push_back(static_cast<T>(97));  // a value cast from an integer that has no name
  } else if constexpr (std::is_same_v<T, std::string>) {
    if (!field.choices.empty()) outside.push_back("no-such-choice");
  }
  return outside;
}

// Calls check(params_default, field, label) for each declared field of every solver.
template <typename Check>
void for_every_field(Check check) {
  for_each_parameter_set([&](auto set) {
    using Params = std::decay_t<decltype(SolverOptions{}.*set)>;
    param::for_each_field<Params>([&](const auto& field) {
      SCOPED_TRACE(std::string(Params::kParameterSet.solver) + " " + field.key);
      check(Params{}, field);
    });
  });
}

TEST(Parameters, EveryDeclaredRangeIsEnforcedWithAMessageNamingTheParameter) {
  int cases = 0;
  for_every_field([&](auto params, const auto& field) {
    for (const auto& bad : values_outside(field)) {
      auto changed = params;
      changed.*field.member = bad;
      const std::string message = rejection(changed);
      EXPECT_NE(message.find(param::label(field)), std::string::npos) << "accepted, or message: " << message;
      ++cases;
    }
  });
  EXPECT_GE(cases, 40);  // every number has at least one bound: a missing one would drop cases
}

TEST(Parameters, EveryNumberDeclaresARangeAndEveryChoiceItsNames) {
  for_every_field([&](auto, const auto& field) {
    using T = typename std::decay_t<decltype(field)>::Value;
    if constexpr (param::is_number_v<T>) {
      EXPECT_TRUE(field.minimum || field.maximum);
    }
    if constexpr (std::is_enum_v<T>) {
      EXPECT_FALSE(field.names.empty());
    }
    EXPECT_NE(std::string(field.help), "");
    EXPECT_EQ(std::string(field.flag).rfind("--", 0), 0U) << field.flag;
  });
}

TEST(Parameters, DefaultsAreAccepted) {
  const SolverOptions defaults;
  EXPECT_EQ(rejection(defaults.nn), "");
  EXPECT_EQ(rejection(defaults.mmas), "");
  EXPECT_EQ(rejection(defaults.mmas_ls), "");
  EXPECT_EQ(rejection(defaults.mip), "");
  EXPECT_EQ(rejection(defaults.exact_dp), "");
}

TEST(Parameters, EachSolversDefaultsRoundTripThroughJson) {
  for_each_parameter_set([&](auto set) {
    using Params = std::decay_t<decltype(SolverOptions{}.*set)>;
    SCOPED_TRACE(Params::kParameterSet.solver);
    const nlohmann::json json = Params{}.to_json();
    const Params back = param::from_json<Params>(json);
    EXPECT_EQ(back.to_json(), json);
    // Every declared field is in the JSON once, so from_json has read back each of them.
    std::size_t fields = 0;
    param::for_each_field<Params>([&](const auto&) { ++fields; });
    EXPECT_EQ(json.size(), fields);
  });
}

TEST(Parameters, FromJsonRefusesMissingUnknownAndMistypedKeys) {
  nlohmann::json json = MmasLsParams{}.to_json();
  json.erase("p_best");
  EXPECT_THROW(param::from_json<MmasLsParams>(json), std::invalid_argument);
  json = MmasLsParams{}.to_json();
  json["p-best"] = 0.1;
  EXPECT_THROW(param::from_json<MmasLsParams>(json), std::invalid_argument);
  json = MmasParams{}.to_json();
  json["trails"] = "both";
  EXPECT_THROW(param::from_json<MmasParams>(json), std::invalid_argument);
  json = MipParams{}.to_json();
  json["warm_start"] = "yes";
  EXPECT_THROW(param::from_json<MipParams>(json), std::invalid_argument);
}

// The JSON blocks written into result files before the parameters were declared once (uavcover
// solve --json at the defaults, before this change): same keys, same values, same types (plus the
// parameters added since: mip orienteering_model, fleet_edge_bound, enumeration_labels,
// branch_and_price, dual_smoothing, subset_row_cuts and limited_memory_cuts, mmas-ls elite_size,
// elite_distance, decomposition, decomposition_share, decomposition_stall and decomposition_uavs).
TEST(Parameters, DefaultJsonIsWhatResultFilesHeldBefore) {
  const SolverOptions defaults;
  EXPECT_EQ(defaults.nn.to_json().dump(), R"({"rule":"nearest-reachable"})");
  EXPECT_EQ(defaults.mmas.to_json().dump(),
            R"({"alpha":1.0,"ants":151,"beta":7.0,"cost_floor":0.5,"deposit":"iteration-best",)"
            R"("heuristic":"score-per-distance","iterations":1000,"pheromone_update":"iteration-best","rho":0.01,)"
            R"("tau_max_rule":"initial","tau_min_schedule":"total","trails":"symmetric"})");
  EXPECT_EQ(defaults.mmas_ls.to_json().dump(),
            R"({"acceptance":0.03,"alpha":1.0,"ants":3,"beta":2.0,"candidates":20,"decomposition":true,)"
            R"("decomposition_share":0.5,"decomposition_stall":0,"decomposition_uavs":3,"elite_distance":0.1,)"
            R"("elite_size":6,)"
            R"("iterations":0,"neighbours":12,)"
            R"("p_best":0.05,"perturbations":8,"pool_backoff":1.0,"pool_capacity":3000,"pool_columns":1500,)"
            R"("pool_interval":50,"pool_nodes":50,)"
            R"("restart_after":0,"rho":0.2,"ruin_fraction":0.3,"score_exponent":1.0,"stall_iterations":0})");
  EXPECT_EQ(defaults.mip.to_json().dump(),
            R"({"branch_and_price":true,"cbc_cuts":false,"connectivity_cuts":true,"distance_phase":true,)"
            R"("dual_smoothing":0.5,"enumeration_labels":3000000,)"
            R"("fleet_edge_bound":false,"incompatibility_cuts":true,"limited_memory_cuts":false,)"
            R"("log":false,"orienteering_model":true,"route_bound":true,"route_bound_share":0.5,)"
            R"("route_enumeration":true,"subset_row_cuts":128,"warm_start":true,"warm_start_iterations":100,)"
            R"("warm_start_solver":"mmas-ls"})");
  EXPECT_EQ(defaults.exact_dp.to_json().dump(), R"({"max_targets":16})");
}

// Checked by hand against the messages written out before the declarations: MMAS and NN name
// their flags (the MMAS text is unchanged); the others name solver, key and flag, and every value
// is printed as the shortest text that reads back ("1", where "1.000000" was).
TEST(Parameters, MessagesReadAsBefore) {
  MmasParams mmas;
  mmas.rho = 1.5;
  EXPECT_EQ(rejection(mmas), "--rho must be in (0, 1), got 1.5");  // unchanged
  MmasLsParams ls;
  ls.p_best = 1.0;  // was "mmas-ls: p_best must be in (0, 1), got 1.000000"
  EXPECT_EQ(rejection(ls), "mmas-ls p_best (--p-best) must be in (0, 1), got 1");
  ls = {};
  ls.stall_iterations = -1;  // was "mmas-ls: stall_iterations must be >= 0 (0 = auto), got -1"
  EXPECT_EQ(rejection(ls), "mmas-ls stall_iterations (--stall-iterations) must be >= 0 (0: automatic), got -1");
  ExactDpParams dp;
  dp.max_targets = 19;  // was "exact-dp max_targets must be in [0, 18], got 19"
  EXPECT_EQ(rejection(dp), "exact-dp max_targets (--dp-max-targets) must be in [0, 18], got 19");
  MipParams mip;
  mip.warm_start_solver = "vroom";  // was "mip warm_start_solver must be nn, mmas or mmas-ls, got 'vroom'"
  EXPECT_EQ(rejection(mip), "mip warm_start_solver (--warm-start-solver) must be one of mmas-ls, mmas, nn; got 'vroom'");
  mmas = {};
  mmas.alpha = -1.0;  // unchanged
  EXPECT_EQ(rejection(mmas), "--alpha must be a finite number >= 0, got -1");
  EXPECT_EQ(parse_nn_rule("nearest-then-home"), NnRule::nearest_then_home);
  try {
    parse_nn_rule("literal");
    ADD_FAILURE() << "accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_EQ(std::string(error.what()),
              "--nn-rule must be one of nearest-reachable, nearest-then-home; got 'literal'");  // unchanged
  }
}

TEST(Parameters, CrossFieldChecksStayAfterTheDeclaredOnes) {
  MmasLsParams ls;
  ls.ants = 0;
  ls.perturbations = 0;
  EXPECT_NE(rejection(ls).find("ants + perturbations"), std::string::npos) << rejection(ls);
  MmasParams mmas;
  mmas.deposit = MmasDeposit::all_ants;
  mmas.pheromone_update = MmasPheromoneUpdate::every_ant;
  EXPECT_NE(rejection(mmas).find("--deposit all-ants"), std::string::npos) << rejection(mmas);
}

TEST(Parameters, EachSolverNamesItsFlagsOnce) {
  for_each_parameter_set([&](auto set) {
    using Params = std::decay_t<decltype(SolverOptions{}.*set)>;
    std::set<std::string> keys;
    std::set<std::string> flags;
    param::for_each_field<Params>([&](const auto& field) {
      EXPECT_TRUE(keys.insert(field.key).second) << field.key;
      EXPECT_TRUE(flags.insert(field.flag).second) << field.flag;
    });
  });
}

}  // namespace
}  // namespace uavcover
