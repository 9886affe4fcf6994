#pragma once
// shard.json, written by `uavcover benchmark` beside its runs.csv: which slice of which benchmark
// the folder holds, every instance it was given and how each ended. It is written once with status
// "running" before the first run and replaced when the shard ends, so a shard killed by the
// scheduler (time limit, node failure) still says so. merge reads the manifests to refuse shards
// that do not add up to the whole benchmark instead of reporting a part as if it were whole.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "experiments/chao_benchmark.h"

namespace uavcover {

struct ShardManifest {
  Shard shard;
  std::vector<int> sets;
  std::string solver;
  int runs = 1;
  Seed first_seed = 1;
  double time_limit_s = 0.0;
  // The solver's parameters as its runs print them; null in manifests from before they were kept.
  nlohmann::json parameters;
  std::string status = "running";      // "running", "complete", "failed" or "interrupted"
  std::vector<std::string> instances;  // given to the shard, in catalogue order
  std::vector<std::string> finished;   // instances whose every run is in runs.csv
  std::vector<BenchmarkFailure> failures;  // runs that threw instead of returning a validated result
};

// The manifest of a shard about to run `instances` under `options` (status "running").
ShardManifest start_manifest(const BenchmarkOptions& options, const std::vector<ChaoEntry>& instances);
// Marks the instances whose runs all succeeded as finished, records the failures and sets the
// status to "failed" when there are any, else "interrupted" when the stop flag (Ctrl-C) cut runs
// short, else "complete".
void finish_manifest(ShardManifest& manifest, const std::vector<BenchmarkRun>& runs,
                     const std::vector<BenchmarkFailure>& failures, bool stopped = false);

std::string shard_manifest_json(const ShardManifest& manifest);
// Throws InputError naming the file for missing, malformed or inconsistent manifests.
ShardManifest read_shard_manifest(const std::filesystem::path& path);

struct ShardFolder {
  std::string folder;
  ShardManifest manifest;
  std::vector<BenchmarkRun> runs;  // empty when the shard did not finish (no runs.csv is read)
};

// Reads DIR/shard.json and, when the shard ended, DIR/runs.csv. Throws InputError when shard.json
// is missing (a folder no benchmark wrote, or one from before manifests) or malformed.
ShardFolder read_shard_folder(const std::string& folder);

// Everything that keeps the folders from being one whole benchmark, one message per problem, each
// naming the shard (i/N and folder) and, where there is one, the instance: failed runs, shards that
// never finished or were interrupted, runs.csv rows missing or not given to the shard, shards
// missing or given twice, and shards of different benchmarks (solver, sets, runs, first seed, time
// limit, solver parameters or shard count). Empty when the folders hold the whole benchmark.
std::vector<std::string> shard_completeness_problems(const std::vector<ShardFolder>& shards);

}  // namespace uavcover
