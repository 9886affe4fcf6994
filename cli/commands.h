#pragma once
// Each command registers its subcommand and options, and returns the function that runs it.
#include <functional>

#include <CLI/CLI.hpp>

namespace uavcover::cli {

using CommandRunner = std::function<int()>;

CommandRunner add_solve_command(CLI::App& app);
CommandRunner add_info_command(CLI::App& app);
CommandRunner add_validate_command(CLI::App& app);
CommandRunner add_reproduce_command(CLI::App& app);
CommandRunner add_compare_command(CLI::App& app);
CommandRunner add_merge_compare_command(CLI::App& app);
CommandRunner add_benchmark_command(CLI::App& app);
CommandRunner add_merge_command(CLI::App& app);
CommandRunner add_report_command(CLI::App& app);
CommandRunner add_generate_command(CLI::App& app);
CommandRunner add_data_command(CLI::App& app);

}  // namespace uavcover::cli
