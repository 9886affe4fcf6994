// Every solver flag the command line offers comes from a declaration (solvers/parameters.h):
// the cases are generated from those, so a new parameter is covered without a new test.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "cli_runner.h"
#include "solvers/options.h"

namespace uavcover {
namespace {

using testing::CliResult;
using testing::run_cli;
using testing::TempFolder;

TEST(CliParameters, HelpListsEveryDeclaredFlagWithItsHelp) {
  TempFolder dir;
  const CliResult result = run_cli("solve --help", dir);
  ASSERT_EQ(result.status, 0) << result.err;
  for_each_parameter_set([&](auto set) {
    using Params = std::decay_t<decltype(SolverOptions{}.*set)>;
    param::for_each_field<Params>([&](const auto& field) {
      // "--candidates INT=20", or "--no-route-bound{false}" for a flag that switches a default off.
      const std::string flag = field.flag;
      EXPECT_TRUE(result.out.find(flag + " ") != std::string::npos || result.out.find(flag + "{") != std::string::npos)
          << flag;
      EXPECT_NE(result.out.find(field.help), std::string::npos) << field.help;
    });
  });
}

// A value below the lowest each solver's integer or real accepts, given to that solver: exit 2,
// one line naming the flag, before any work.
TEST(CliParameters, AValueBelowEachDeclaredMinimumIsRefusedNamingTheFlag) {
  TempFolder dir;
  int cases = 0;
  for_each_parameter_set([&](auto set) {
    using Params = std::decay_t<decltype(SolverOptions{}.*set)>;
    param::for_each_field<Params>([&](const auto& field) {
      using T = typename std::decay_t<decltype(field)>::Value;
      if constexpr (param::is_number_v<T>) {
        if (!field.minimum) return;
        const std::string below = std::to_string(static_cast<long long>(std::floor(*field.minimum)) - 1);
        const CliResult result = run_cli("solve gen:uniform:8:1 --uavs 2 --range CD --quiet --solver " +
                                             std::string(Params::kParameterSet.solver) + " " + field.flag + " " + below,
                                         dir);
        EXPECT_EQ(result.status, 2) << field.flag << " " << below << ": " << result.err;
        EXPECT_NE(result.err.find(field.flag), std::string::npos) << result.err;
        EXPECT_EQ(result.out, "");
        ++cases;
      }
    });
  });
  EXPECT_GE(cases, 20);
}

}  // namespace
}  // namespace uavcover
