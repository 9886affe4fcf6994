// `uavcover report ttt DIR...`: charts drawn from benchmark output folders. ttt: the time to the
// best-known score of one or more `benchmark chao` folders, one curve each (docs/benchmark.md).
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "cli/exit_codes.h"
#include "experiments/chao_benchmark.h"
#include "experiments/output_batch.h"
#include "experiments/time_to_target.h"
#include "reports/output_paths.h"
#include "reports/table.h"
#include "reports/text_format.h"

namespace uavcover::cli {
namespace {

namespace fs = std::filesystem;

struct ReportArgs {
  std::string chart;
  std::vector<std::string> folders;
  std::string csv_path;
  std::string svg_path;
};

int run_report(const ReportArgs& args) {
  if (args.chart != "ttt") throw std::invalid_argument("report must be 'ttt', got '" + args.chart + "'");
  OutputBatch::check_writable({args.csv_path, args.svg_path});
  std::vector<NamedPath> inputs;
  for (const std::string& folder : args.folders) inputs.push_back({"benchmark file", fs::path(folder) / "runs.csv"});
  check_output_paths({{"--csv", args.csv_path}, {"--svg", args.svg_path}}, inputs);
  // Every folder is read and judged before anything is written.
  std::vector<std::vector<BenchmarkRun>> folder_runs;
  std::map<std::string, int> solver_count;
  for (const std::string& folder : args.folders) {
    folder_runs.push_back(read_benchmark_csv(fs::path(folder) / "runs.csv"));
    if (!folder_runs.back().empty()) ++solver_count[folder_runs.back().front().solver];
  }
  std::vector<TimeToTargetCurve> curves;
  MarkdownTable table({"curve", "runs", "at BKS", "median s to BKS", "longest run s"},
                      {Align::left, Align::right, Align::right, Align::right, Align::right});
  for (std::size_t k = 0; k < args.folders.size(); ++k) {
    const std::string source = (fs::path(args.folders[k]) / "runs.csv").string();
    const std::string solver = folder_runs[k].empty() ? std::string("none") : folder_runs[k].front().solver;
    // Two folders of one solver (other settings, say) are told apart by their folders.
    const std::string label = solver_count[solver] > 1 ? solver + " (" + args.folders[k] + ")" : solver;
    curves.push_back(time_to_target_curve(folder_runs[k], label, source));
    const TimeToTargetCurve& curve = curves.back();
    const std::size_t reached = curve.reached_cpu_s.size();
    table.add_row({curve.label, std::to_string(curve.runs), std::to_string(reached),
                   reached == 0 ? std::string("-") : format_fixed(curve.reached_cpu_s[(reached - 1) / 2], 4),
                   format_fixed(curve.longest_run_cpu_s, 3)});
  }
  OutputBatch outputs;
  if (!args.csv_path.empty()) outputs.add(args.csv_path, time_to_target_csv(curves));
  if (!args.svg_path.empty()) {
    outputs.add(args.svg_path, time_to_target_chart(curves, "Chao benchmark: time to the best-known score"));
  }
  outputs.write_all();
  std::cout << "Time to the best-known score (CPU seconds)\n\n" << table.to_markdown();
  return kSuccess;
}

}  // namespace

CommandRunner add_report_command(CLI::App& app) {
  auto args = std::make_shared<ReportArgs>();
  CLI::App* command =
      app.add_subcommand("report", "draw charts from benchmark output folders: ttt (time to the best-known score)");
  command->add_option("chart", args->chart, "chart: ttt")->required();
  command->add_option("folders", args->folders, "benchmark output folders (each with runs.csv)")->required();
  command->add_option("--csv", args->csv_path, "write the curves' steps as CSV");
  command->add_option("--svg", args->svg_path, "write the chart");
  return [args, command] { return command->parsed() ? run_report(*args) : -1; };
}

}  // namespace uavcover::cli
