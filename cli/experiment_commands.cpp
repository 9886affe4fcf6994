// The experiment commands: reproduce, compare, merge-compare, benchmark and merge.
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>
#include <thread>

#include "cli/commands.h"
#include "cli/exit_codes.h"
#include "cli/interrupt.h"
#include "cli/number_option.h"
#include "cli/options.h"
#include "cli/progress.h"
#include "experiments/chao_benchmark.h"
#include "experiments/compare.h"
#include "experiments/output_batch.h"
#include "experiments/readings.h"
#include "experiments/reproduce.h"
#include "experiments/run.h"
#include "experiments/shard_manifest.h"
#include "experiments/time_to_target.h"
#include "reports/atomic_file.h"
#include "reports/output_paths.h"

namespace uavcover::cli {
namespace {

namespace fs = std::filesystem;

constexpr int kMaxInt = std::numeric_limits<int>::max();

// Everything a command that fills a folder does before its first run: create the folder, prove it
// writable, lock it against a second run, and refuse outputs that would overwrite an input.
struct OutputFolder {
  OutputFolder(const std::string& folder, const std::vector<std::string>& files, const std::vector<NamedPath>& inputs)
      : lock(prepared(folder)) {
    std::vector<NamedPath> outputs;
    for (const std::string& file : files) outputs.push_back({"--out", fs::path(folder) / file});
    check_output_paths(outputs, inputs);
  }
  static fs::path prepared(const std::string& folder) {
    prepare_output_folder(folder);
    return folder;
  }
  OutputFolderLock lock;
};

int default_workers() { return std::max(1U, std::thread::hardware_concurrency()); }

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> items;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    if (comma > start) items.push_back(text.substr(start, comma - start));
    start = comma + 1;
  }
  return items;
}

// ---- reproduce ----

struct ReproduceArgs {
  SolverParameterArgs parameters;
  std::string table = "all";
  std::string out = "results/reproduction";
  std::string solvers;
  double extra_time_limit_s = 0.0;
  double bound_time_limit_s = 60.0;
  ReproduceOptions options;
  std::string readings;       // --readings: the sweep instead of the tables
  std::string readings_shard;                // --shard i/N: one cluster slice of the sweep
  std::vector<std::string> readings_merge;   // --merge DIR...: the shards' folders put together
  std::string paper_reading;  // --paper-reading: a named preset of the MMAS/NN/distance flags
  std::string distances;
  bool nn_only = false;
  bool quiet = false;
};

int run_readings_sweep(ReproduceArgs& args) {
  ReadingsOptions sweep;
  sweep.readings = reading_set(args.readings);
  sweep.runs = args.options.runs;
  sweep.threads = args.options.threads;
  sweep.instance = args.options.instance;
  sweep.data_dir = args.options.data_dir;
  sweep.solver_options = args.options.solver_options;
  sweep.stop_flag = args.options.stop_flag;
  sweep.nn_only = args.nn_only;
  if (!args.readings_merge.empty()) {
    if (!args.readings_shard.empty()) throw std::invalid_argument("--merge puts shards together; drop --shard");
    const std::string text = merge_readings(sweep, args.readings_merge, args.out);
    std::cout << text << "Wrote " << args.out << "/readings.md, readings.svg, readings_rows.csv and runs.csv from "
              << args.readings_merge.size() << " shard(s)\n";
    return kSuccess;
  }
  if (!args.readings_shard.empty()) sweep.shard = parse_shard(args.readings_shard);
  ProgressPrinter progress("readings", 0, !args.quiet);
  const std::string text = sweep_readings(sweep, args.out, [&](std::size_t done, std::size_t total) {
    progress.count(static_cast<long long>(done), static_cast<long long>(total), "runs");
  });
  progress.finish();
  std::cout << text << "Wrote " << args.out << "/readings.md, readings.svg, readings_rows.csv and runs.csv"
            << (sweep.shard ? " and shard.json" : "") << "\n";
  return status_after_interrupt(args.options.stop_flag, kSuccess);
}

int run_reproduce(ReproduceArgs& args) {
  args.options.tables = parse_table_list(args.table);
  args.options.extra_solvers = split_list(args.solvers);
  args.options.extra_time_limit_s = args.extra_time_limit_s;
  args.options.bound_time_limit_s = args.bound_time_limit_s;
  args.options.stop_flag = install_interrupt_handler();
  // The shared ant-colony options set the paper's MMAS; extra solvers keep their own defaults.
  args.options.solver_options = args.parameters.resolve({"mmas"});
  if (!args.distances.empty()) args.options.distances = parse_distance_convention(args.distances);
  if (args.readings.empty() && (!args.readings_shard.empty() || !args.readings_merge.empty())) {
    throw std::invalid_argument("--shard and --merge split a --readings sweep; the tables run whole");
  }
  if (!args.readings.empty()) {
    if (!args.paper_reading.empty() || !args.distances.empty()) {
      throw std::invalid_argument("--readings sweeps the readings itself; drop --paper-reading and --distances");
    }
    return run_readings_sweep(args);
  }
  // A preset sets its flags over the ones given.
  if (!args.paper_reading.empty()) {
    const PaperReading reading = paper_reading_preset(args.paper_reading);
    apply_reading(reading, args.options.solver_options, args.options.distances);
    args.options.reading = args.paper_reading + " (" + reading.command_line() + ")";
  }
  std::vector<std::string> solvers = {"nn", "mmas"};
  solvers.insert(solvers.end(), args.options.extra_solvers.begin(), args.options.extra_solvers.end());
  check_solvers(solvers, args.options.solver_options);
  std::vector<std::string> files = {"runs.csv", "index.html"};
  for (int table : args.options.tables) {
    files.push_back("table" + std::to_string(table) + ".md");
    files.push_back("table" + std::to_string(table) + ".svg");
  }
  const OutputFolder folder(args.out, files,
                            instance_inputs(args.options.instance, args.options.data_dir));
  ProgressPrinter progress("reproduce", 0, !args.quiet);
  const std::string text = reproduce_paper(args.options, args.out, [&](std::size_t done, std::size_t total) {
    progress.count(static_cast<long long>(done), static_cast<long long>(total), "runs");
  });
  progress.finish();
  std::cout << text << "Wrote " << args.out << "/runs.csv, table*.md, table*.svg and index.html\n";
  return status_after_interrupt(args.options.stop_flag, kSuccess);
}

// ---- compare ----

struct CompareArgs {
  InstanceArgs instance;
  SolverArgs run;
  std::string solvers = "nn,mmas,mip";
  int samples = 10;
  std::string shard = "1/1";
  std::string csv_path;
  std::string svg_path;
  bool quiet = false;
};

int report_compare(const CompareReport& report, const std::string& csv_path, const std::string& svg_path) {
  OutputBatch outputs;
  if (!csv_path.empty()) outputs.add(csv_path, compare_csv(report));
  if (!svg_path.empty()) outputs.add(svg_path, compare_gap_chart(report));
  outputs.write_all();
  std::cout << compare_markdown(report);
  if (!report.violations.empty()) {
    std::cerr << "uavcover: " << report.violations.size() << " result(s) above a proven bound, first: "
              << report.violations.front() << '\n';
    return kBoundViolation;
  }
  return kSuccess;
}

int run_compare_command(CompareArgs& args) {
  CompareOptions options;
  options.instance = args.instance.instance;
  options.load = args.instance.load_options();
  options.samples = args.samples;
  options.shard = parse_shard(args.shard);
  options.solvers = split_list(args.solvers);
  options.seed = args.run.seed;
  options.time_limit_s = args.run.time_limit_s;
  options.threads = args.run.threads;
  options.solver_options = args.run.parameters.resolve({"mmas", "mmas-ls"});
  options.stop_flag = install_interrupt_handler();
  OutputBatch::check_writable({args.csv_path, args.svg_path});
  check_output_paths({{"--csv", args.csv_path}, {"--svg", args.svg_path}},
                     instance_inputs(args.instance.instance, args.instance.data_dir));

  ProgressPrinter progress("compare", 0, !args.quiet);
  const CompareReport report = run_compare(options, [&](std::size_t done, std::size_t total) {
    progress.count(static_cast<long long>(done), static_cast<long long>(total), "solver runs");
  });
  progress.finish();
  return status_after_interrupt(options.stop_flag, report_compare(report, args.csv_path, args.svg_path));
}

struct MergeCompareArgs {
  std::vector<std::string> csv_files;
  int samples = 0;
  std::string csv_path;
  std::string svg_path;
};

int run_merge_compare(const MergeCompareArgs& args) {
  OutputBatch::check_writable({args.csv_path, args.svg_path});
  std::vector<NamedPath> inputs;
  for (const std::string& file : args.csv_files) inputs.push_back({"shard file", file});
  check_output_paths({{"--csv", args.csv_path}, {"--svg", args.svg_path}}, inputs);
  std::vector<std::vector<CompareSample>> shards;
  for (const std::string& file : args.csv_files) shards.push_back(read_compare_csv(file));
  return report_compare(merge_compare_samples(std::move(shards), args.samples), args.csv_path, args.svg_path);
}

// ---- benchmark and merge ----

struct BenchmarkArgs {
  std::string suite;
  std::string sets = "all";
  std::string shard = "1/1";
  std::string out = "results/chao";
  BenchmarkOptions options;
  SolverArgs run;
  int runs = 1;
  bool quiet = false;
};

const std::vector<std::string> kBenchmarkFiles = {"shard.json", "runs.csv", "gaps.svg", "ttt.csv", "ttt.svg",
                                                  "report.md"};

// `manifest`: the benchmark's own shard.json, written with the report; a merge writes none.
int report_benchmark(const std::vector<BenchmarkRun>& runs, const std::string& out_dir,
                     const ShardManifest* manifest = nullptr) {
  const std::string solver = runs.empty() ? std::string("none") : runs.front().solver;
  const BenchmarkReport report = summarise_benchmark(runs);
  std::string markdown = benchmark_markdown(report, solver);
  // The time-to-target chart needs a BKS to reach (and CPU times, which shards from before them lack).
  std::optional<TimeToTargetCurve> curve;
  try {
    curve = time_to_target_curve(runs, solver, (fs::path(out_dir) / "runs.csv").string());
  } catch (const std::invalid_argument& error) {
    markdown += "\nNo time-to-target chart (ttt.svg): " + std::string(error.what()) + ".\n";
  }
  fs::create_directories(out_dir);
  OutputBatch outputs;  // renamed into place in this order: the report last
  if (manifest != nullptr) outputs.add((fs::path(out_dir) / "shard.json").string(), shard_manifest_json(*manifest));
  outputs.add((fs::path(out_dir) / "runs.csv").string(), benchmark_csv(runs));
  outputs.add((fs::path(out_dir) / "gaps.svg").string(), benchmark_gap_chart(report, solver));
  if (curve) {
    outputs.add((fs::path(out_dir) / "ttt.csv").string(), time_to_target_csv({*curve}));
    outputs.add((fs::path(out_dir) / "ttt.svg").string(),
                time_to_target_chart({*curve}, "Chao benchmark: time to the best-known score (" + solver + ")"));
  } else {
    for (const char* name : {"ttt.csv", "ttt.svg"}) fs::remove(fs::path(out_dir) / name);  // an earlier run's
  }
  outputs.add((fs::path(out_dir) / "report.md").string(), markdown);
  outputs.write_all();
  std::cout << markdown << "Wrote " << out_dir << "/runs.csv, gaps.svg, " << (curve ? "ttt.csv, ttt.svg, " : "")
            << "and report.md\n";
  if (!report.violations.empty()) {
    std::cerr << "uavcover: " << report.violations.size()
              << " result(s) above a proven optimum or the trivial bound, first: " << report.violations.front() << '\n';
    return kBoundViolation;
  }
  return kSuccess;
}

int run_benchmark(BenchmarkArgs& args) {
  if (args.suite != "chao") throw std::invalid_argument("benchmark suite must be 'chao', got '" + args.suite + "'");
  BenchmarkOptions& options = args.options;
  options.sets = parse_set_list(args.sets);
  options.shard = parse_shard(args.shard);
  options.solver = args.run.solver;
  options.runs = args.runs;
  options.first_seed = args.run.seed;
  options.time_limit_s = args.run.time_limit_s;
  options.threads = args.run.threads;
  options.solver_options = args.run.options();
  options.stop_flag = install_interrupt_handler();
  check_solvers({options.solver}, options.solver_options);
  const OutputFolder folder(args.out, kBenchmarkFiles, {});
  // shard.json goes first and says "running" until the shard ends, so that a shard killed on the way
  // (a cluster's time limit, say) cannot pass for a finished one.
  ShardManifest manifest =
      start_manifest(options, select_instances(load_chao_catalogue(options.data_dir), options.sets, options.shard));
  write_file_atomically(fs::path(args.out) / "shard.json", shard_manifest_json(manifest));

  ProgressPrinter progress("benchmark", 0, !args.quiet);
  std::vector<BenchmarkFailure> failures;
  const auto runs = run_chao_benchmark(
      options,
      [&](std::size_t done, std::size_t total, const BenchmarkRun& last) {
        progress.count(static_cast<long long>(done), static_cast<long long>(total), last.instance);
      },
      &failures);
  progress.finish();
  finish_manifest(manifest, runs, failures, options.stop_flag != nullptr && options.stop_flag->load());
  if (failures.empty()) return status_after_interrupt(options.stop_flag, report_benchmark(runs, args.out, &manifest));

  // No report of a part as if it were the whole: the runs that succeeded and the manifest naming
  // every failure, which merge refuses.
  OutputBatch outputs;
  outputs.add((fs::path(args.out) / "runs.csv").string(), benchmark_csv(runs));
  outputs.add((fs::path(args.out) / "shard.json").string(), shard_manifest_json(manifest));
  outputs.write_all();
  // A report an earlier run left in the folder would now describe other results.
  for (const char* name : {"report.md", "gaps.svg", "ttt.csv", "ttt.svg"}) fs::remove(fs::path(args.out) / name);
  const bool all_bad_input =
      std::all_of(failures.begin(), failures.end(), [](const BenchmarkFailure& f) { return f.bad_input; });
  std::cerr << "uavcover: error: " << failures.size() << " of " << failures.size() + runs.size()
            << " run(s) failed, first: " << failures.front().instance << " run " << failures.front().run << ": "
            << failures.front().error << " (the other runs are in " << args.out << "/runs.csv, every failure in "
            << args.out << "/shard.json; no report written)\n";
  return all_bad_input ? kBadInput : kFailure;
}

struct MergeArgs {
  std::vector<std::string> folders;
  std::string out = "results/chao-merged";
};

int run_merge(const MergeArgs& args) {
  std::vector<NamedPath> inputs;
  for (const std::string& folder : args.folders) {
    inputs.push_back({"shard file", fs::path(folder) / "runs.csv"});
    inputs.push_back({"shard file", fs::path(folder) / "shard.json"});
  }
  // The shards are judged before the output folder is made, so that a refusal writes nothing.
  std::vector<ShardFolder> folders;
  for (const std::string& folder : args.folders) folders.push_back(read_shard_folder(folder));
  const std::vector<std::string> problems = shard_completeness_problems(folders);
  if (!problems.empty()) {
    for (const std::string& problem : problems) std::cerr << "uavcover: merge: " << problem << '\n';
    std::cerr << "uavcover: error: refusing to merge: the " << folders.size()
              << " folder(s) are not one whole benchmark (" << problems.size()
              << " problem(s) above); nothing written\n";
    return kBadInput;
  }
  const OutputFolder out(args.out, kBenchmarkFiles, inputs);
  std::vector<std::vector<BenchmarkRun>> shards;
  for (ShardFolder& folder : folders) shards.push_back(std::move(folder.runs));
  return report_benchmark(merge_benchmark_runs(std::move(shards)), args.out);
}

}  // namespace

CommandRunner add_reproduce_command(CLI::App& app) {
  auto args = std::make_shared<ReproduceArgs>();
  args->options.threads = default_workers();
  CLI::App* command = app.add_subcommand("reproduce", "re-run the paper's ch150 experiments (Tables 3-5)");
  command->add_option("--table", args->table, "3, 4, 5 or all")->capture_default_str();
  add_number_option(*command, "--runs", args->options.runs, "MMAS runs per row (seeds 1..runs)", 1, kMaxInt, true);
  command->add_option("--out", args->out, "output folder")->capture_default_str();
  command->add_flag("--quick", args->options.quick, "smoke test: 20 iterations, 2 runs");
  command->add_option("--solvers", args->solvers, "extra solvers as more columns, e.g. mmas-ls");
  add_number_option(*command, "--solver-time-limit", args->extra_time_limit_s, "seconds per run of an extra solver",
                    0.0, kMaxTimeLimitSeconds);
  command->add_flag("--bounds", args->options.bounds, "add the MIP's upper bound per row");
  add_number_option(*command, "--bound-time-limit", args->bound_time_limit_s, "seconds of MIP per row", 0.0,
                    kMaxTimeLimitSeconds, true);
  add_number_option(*command, "--threads", args->options.threads, "rows and runs in parallel", 1, kMaxInt, true);
  command->add_option("--instance", args->options.instance, "instance to run on")->capture_default_str();
  command->add_option("--data-dir", args->options.data_dir, "first place to look for the instance");
  command->add_option("--distances", args->distances, "distances from coordinates: real, nint, floor, ceil, tsplib");
  command->add_option("--paper-reading", args->paper_reading,
                      "a named reading of the paper's gaps: default, closest (docs/reproduction.md)");
  command->add_option("--readings", args->readings,
                      "sweep readings instead: ofat, combinations, or a comma list such as "
                      "deposit=own-route+distances=floor (docs/reproduction.md)");
  command->add_flag("--nn-only", args->nn_only, "with --readings: NN alone, ranked by NN's error");
  command->add_option("--shard", args->readings_shard,
                      "with --readings: run the i-th of N disjoint slices of the readings: i/N (docs/cluster.md)");
  command->add_option("--merge", args->readings_merge,
                      "with --readings: put the shards' folders together into --out instead of running")
      ->expected(1, -1);
  add_solver_parameter_options(*command, args->parameters);
  command->add_flag("--quiet,-q", args->quiet, "no progress on stderr");
  return [args, command] { return command->parsed() ? run_reproduce(*args) : -1; };
}

CommandRunner add_compare_command(CLI::App& app) {
  auto args = std::make_shared<CompareArgs>();
  CLI::App* command =
      app.add_subcommand("compare", "heuristics against the optimum on subsamples (exit 3 if one beats a bound)");
  add_instance_argument(*command, args->instance);
  add_fleet_options(*command, args->instance);
  add_data_options(*command, args->instance);
  add_number_option(*command, "--samples", args->samples, "subsample seeds 1..S", 1, kMaxInt, true);
  command->add_option("--shard", args->shard, "run the i-th of N disjoint slices of the samples: i/N")
      ->capture_default_str();
  command->add_option("--solvers", args->solvers, "comma-separated solvers")->capture_default_str();
  command->add_option("--csv", args->csv_path, "write every run as CSV");
  command->add_option("--svg", args->svg_path, "write a chart of the gaps");
  add_run_options(*command, args->run, false);
  command->add_flag("--quiet,-q", args->quiet, "no progress on stderr");
  return [args, command] { return command->parsed() ? run_compare_command(*args) : -1; };
}

CommandRunner add_merge_compare_command(CLI::App& app) {
  auto args = std::make_shared<MergeCompareArgs>();
  CLI::App* command = app.add_subcommand(
      "merge-compare", "combine the --csv files of compare --shard runs (refused unless every sample is there)");
  command->add_option("csv_files", args->csv_files, "the shards' compare CSV files")->required();
  command->add_option("--samples", args->samples, "the shards' --samples S: seeds 1..S must all be there")
      ->required()
      ->check(CLI::PositiveNumber);
  command->add_option("--csv", args->csv_path, "write every run as CSV");
  command->add_option("--svg", args->svg_path, "write a chart of the gaps");
  return [args, command] { return command->parsed() ? run_merge_compare(*args) : -1; };
}

CommandRunner add_benchmark_command(CLI::App& app) {
  auto args = std::make_shared<BenchmarkArgs>();
  args->run.solver = "mmas-ls";
  CLI::App* command = app.add_subcommand("benchmark", "run a solver on the Chao TOP benchmark against the BKS");
  command->add_option("suite", args->suite, "benchmark suite: chao")->required();
  command->add_option("--sets", args->sets, "sets 1..7: 1,2,3 or 4-7 or all")->capture_default_str();
  add_number_option(*command, "--runs", args->runs, "runs per instance (seeds --seed, --seed + 1, ...)", 1, kMaxInt,
                    true);
  command->add_option("--shard", args->shard, "run the i-th of N disjoint slices: i/N")->capture_default_str();
  command->add_option("--out", args->out, "output folder")->capture_default_str();
  command->add_option("--data-dir", args->options.data_dir, "first place to look for chao/");
  add_run_options(*command, args->run);
  command->get_option("--seed")->description("seed of run 1; run k uses --seed + k - 1 (same seed, same result)");
  command->add_flag("--quiet,-q", args->quiet, "no progress on stderr");
  return [args, command] { return command->parsed() ? run_benchmark(*args) : -1; };
}

CommandRunner add_merge_command(CLI::App& app) {
  auto args = std::make_shared<MergeArgs>();
  CLI::App* command = app.add_subcommand("merge", "combine benchmark shard folders into one report (refused unless whole)");
  command->add_option("folders", args->folders, "shard output folders (each with shard.json and runs.csv)")->required();
  command->add_option("--out", args->out, "output folder")->capture_default_str();
  return [args, command] { return command->parsed() ? run_merge(*args) : -1; };
}

}  // namespace uavcover::cli
