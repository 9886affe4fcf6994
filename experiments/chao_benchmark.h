#pragma once
// `uavcover benchmark chao`: one solver on every selected Chao instance, every result validated and
// compared with the best-known score. Shards split the instance list into disjoint slices for a
// cluster job array; merge_benchmark_runs() puts the shards' CSVs back together.
#include <atomic>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "experiments/chao_catalogue.h"
#include "experiments/shard.h"
#include "solvers/options.h"

namespace uavcover {

struct BenchmarkOptions {
  std::vector<int> sets = {1, 2, 3, 4, 5, 6, 7};
  std::string solver = "mmas-ls";
  int runs = 1;
  Seed first_seed = 1;  // run k (1..runs) uses seed first_seed + k - 1
  double time_limit_s = 0.0;  // per run; <= 0: the solver's own budget
  int threads = 1;            // instances run in parallel, each solver on one thread
  Shard shard;
  SolverOptions solver_options;
  std::string data_dir;
  const std::atomic<bool>* stop_flag = nullptr;
};

// One validated run, as a row of runs.csv.
struct BenchmarkRun {
  int order = 0;  // position in the catalogue, so merged shards sort back into place
  std::string instance;
  int set = 0;
  std::string solver;
  int run = 1;
  Seed seed = 1;
  Score score = 0;
  std::optional<Score> bks;  // none without a BKS file: written "n/a"
  bool bks_proven = false;
  Score reachable_score = 0;
  int covered = 0;
  Distance distance = 0.0;
  double time_s = 0.0;
  bool interrupted = false;  // the solver stopped early (its time limit or the stop flag)
  std::optional<double> bound;
  bool optimal = false;
  bool cut_short = false;    // the stop flag (SIGINT) came before the run ended: not a result
  // CPU seconds of the run's thread (the solver runs on one), and the CPU seconds at which its best
  // score first reached the BKS: at the first progress report at or above it, or the whole run when
  // the solver reports no progress (nn) or reached it after its last report. None when the final,
  // validated score is below the BKS or there is no BKS. Both none in runs.csv files written before
  // these columns existed.
  std::optional<double> cpu_s;
  std::optional<double> bks_cpu_s;
};

// Instances of the selected sets that belong to the shard: the k-th selected instance (0-based)
// goes to shard (k mod N) + 1, which spreads large and small instances evenly.
std::vector<ChaoEntry> select_instances(const ChaoCatalogue& catalogue, const std::vector<int>& sets,
                                        const Shard& shard);

// A run that threw instead of returning a validated result: a bad instance file, a solver refusing
// the instance, or a solution the validator rejected.
struct BenchmarkFailure {
  std::string instance;
  int run = 1;
  std::string error;       // the exception's message (a bad file's message names the file and line)
  bool bad_input = false;  // an InputError: the instance file, not the solver, is at fault
};

using BenchmarkProgress = std::function<void(std::size_t done, std::size_t total, const BenchmarkRun&)>;
// Without `failures`, the first run that throws stops the benchmark and its exception propagates.
// With it, such runs are recorded there, the other runs still go ahead, and only the runs that
// succeeded are returned.
std::vector<BenchmarkRun> run_chao_benchmark(const BenchmarkOptions& options,
                                             const BenchmarkProgress& progress = {},
                                             std::vector<BenchmarkFailure>* failures = nullptr);

std::string benchmark_csv(const std::vector<BenchmarkRun>& runs);
// Reads runs.csv; the cut_short, cpu_s and bks_cpu_s columns may be missing (files written before
// they existed).
std::vector<BenchmarkRun> read_benchmark_csv(const std::filesystem::path& path);
// Concatenates shard runs, sorted by catalogue order and run; std::invalid_argument when one
// (instance, run) appears twice or the solvers differ.
std::vector<BenchmarkRun> merge_benchmark_runs(std::vector<std::vector<BenchmarkRun>> shards);

struct SetSummary {
  std::string label;  // "1".."7" or "all"
  int instances = 0;
  int instances_with_bks = 0;  // the BKS figures below cover these only
  int runs = 0;
  int reached_bks = 0;   // instances whose best run reaches the BKS
  int above_bks = 0;     // instances whose best run beats a BKS not marked proven (new best)
  int proven = 0;        // instances with a run proven optimal by the solver (exact solvers)
  int proven_equal_bks = 0;  // of those, BKS marked proven and equal to our optimum
  double mean_gap_percent = 0.0;   // over all runs with a BKS
  double worst_gap_percent = 0.0;
  double mean_time_s = 0.0;
  double max_time_s = 0.0;
};

struct BenchmarkReport {
  std::vector<SetSummary> sets;  // one per set present, then "all"
  std::vector<std::string> misses;      // instances whose best run is below the BKS, with gaps
  std::vector<std::string> improvements;  // best runs above an unproven BKS
  // Bugs: a score above a proven BKS or above the trivial bound, or (exact solvers) a bound or a
  // proven optimum below the BKS, which is the score of a known solution.
  std::vector<std::string> violations;
  std::vector<std::string> cut_short;  // "p2.2.a run 1": runs the stop flag (SIGINT) cut short
  // With several seeds: per seed, how many of its runs (of instances with a BKS) reach the BKS,
  // "seed 2: 381 of 387", so that a target per seed can be read off the report.
  std::vector<std::string> per_seed;
  // Instances proven optimal here whose BKS the BKS file does not mark proven (new proofs), and
  // instances left unproven with their tightest bound. Filled from every run's proof and bound;
  // report.md prints them for exact solvers only (a heuristic's bound is the trivial one).
  std::vector<std::string> newly_proven;
  std::vector<std::string> open_bounds;
};

// Gap of a score to the BKS in percent (0 when the BKS is 0); negative when above.
double gap_percent(Score score, Score bks);
inline constexpr const char* kNoBks = "n/a";
BenchmarkReport summarise_benchmark(const std::vector<BenchmarkRun>& runs);
std::string benchmark_markdown(const BenchmarkReport& report, const std::string& solver);
std::string benchmark_gap_chart(const BenchmarkReport& report, const std::string& solver);

}  // namespace uavcover
