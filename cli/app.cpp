#include "cli/app.h"

#include <iostream>
#include <vector>

#include "cli/commands.h"
#include "cli/exit_codes.h"
#include "experiments/run.h"
#include "instances/input_error.h"

namespace uavcover::cli {

int run(int argc, char** argv) {
  CLI::App app{"uavcover: plan UAV routes that cover the most targets (team orienteering)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "uavcover 0.1.0");
  std::vector<CommandRunner> commands = {
      add_solve_command(app),
      add_info_command(app),
      add_validate_command(app),
      add_reproduce_command(app),
      add_compare_command(app),
      add_merge_compare_command(app),
      add_benchmark_command(app),
      add_merge_command(app),
      add_report_command(app),
      add_generate_command(app),
      add_data_command(app),
  };
  try {
    try {
      app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
      return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
      return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
      return app.exit(e);
    } catch (const CLI::ParseError& e) {
      std::cerr << "uavcover: error: " << e.what() << " (see --help)\n";
      return kBadInput;
    }
    for (const auto& command : commands) {
      const int status = command();
      if (status >= 0) return status;
    }
    return kFailure;
  } catch (const InputError& e) {
    std::cerr << "uavcover: error: " << e.what() << '\n';
    return kBadInput;
  } catch (const std::invalid_argument& e) {
    std::cerr << "uavcover: error: " << e.what() << '\n';
    return kBadInput;
  } catch (const InfeasibleSolution& e) {
    std::cerr << "uavcover: internal error: " << e.what() << '\n';
    return kFailure;
  } catch (const std::exception& e) {
    std::cerr << "uavcover: error: " << e.what() << '\n';
    return kFailure;
  }
}

}  // namespace uavcover::cli
