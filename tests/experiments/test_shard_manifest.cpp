#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "experiments/chao_catalogue.h"
#include "experiments/shard_manifest.h"
#include "instances/input_error.h"
#include "tests/experiments/chao_fixture.h"
#include "tests/temp_folder.h"
#include "tests/benchmark_data.h"

namespace uavcover {
namespace {

using testing::TempFolder;
using test_support::write_chao_data;

// Runs shard i/N of the options' benchmark the way `uavcover benchmark` does and returns the
// folder merge would read (in memory, named "shard-i").
ShardFolder run_shard(BenchmarkOptions options, int index, int count) {
  options.shard = {index, count};
  ShardFolder folder;
  folder.folder = "shard-" + std::to_string(index);
  folder.manifest =
      start_manifest(options, select_instances(load_chao_catalogue(options.data_dir), options.sets, options.shard));
  std::vector<BenchmarkFailure> failures;
  folder.runs = run_chao_benchmark(options, {}, &failures);
  finish_manifest(folder.manifest, folder.runs, failures);
  return folder;
}

bool mentions(const std::vector<std::string>& problems, const std::string& text) {
  for (const std::string& problem : problems) {
    if (problem.find(text) != std::string::npos) return true;
  }
  return false;
}

std::string joined(const std::vector<std::string>& problems) {
  std::string text;
  for (const std::string& problem : problems) text += problem + "\n";
  return text;
}

BenchmarkOptions nn_on_set(int set) {
  BenchmarkOptions options;
  options.sets = {set};
  options.solver = "nn";
  options.runs = 2;
  return options;
}

// The one problem shard_completeness_problems finds in `shards` (a failure, and "", unless there
// is exactly one).
std::string only_problem(const std::vector<ShardFolder>& shards) {
  const std::vector<std::string> problems = shard_completeness_problems(shards);
  EXPECT_EQ(problems.size(), 1U) << joined(problems);
  return problems.size() == 1 ? problems[0] : std::string{};
}

// Two tiny set-1 instances written to `dir`, one run each with `solver`.
BenchmarkOptions two_tiny_instances(const TempFolder& dir, const std::string& solver) {
  write_chao_data(dir.path(), {"p1.2.za", "p1.2.zb"});
  BenchmarkOptions options;
  options.sets = {1};
  options.solver = solver;
  options.data_dir = dir.path().string();
  return options;
}

TEST(ShardManifest, JsonRoundTripKeepsEveryField) {
  ShardManifest manifest;
  manifest.shard = {2, 3};
  manifest.sets = {1, 4};
  manifest.solver = "mmas-ls";
  manifest.runs = 3;
  manifest.time_limit_s = 1.5;
  manifest.instances = {"p1.2.a", "p4.3.b"};
  finish_manifest(manifest, {}, {{"p1.2.a", 2, "p1.2.a.txt:3: bad", true}});
  TempFolder dir;
  const auto path = dir.path() / "shard.json";
  std::ofstream(path) << shard_manifest_json(manifest);
  const ShardManifest back = read_shard_manifest(path);
  EXPECT_EQ(shard_manifest_json(back), shard_manifest_json(manifest));
  EXPECT_EQ(back.status, "failed");
  EXPECT_EQ(back.shard.index, 2);
  ASSERT_EQ(back.failures.size(), 1U);
  EXPECT_EQ(back.failures[0].run, 2);

  std::ofstream(path) << "{\"format\": \"uavcover-shard/1\", \"shard\": {\"index\": 3, \"count\": 2}}";
  EXPECT_THROW(read_shard_manifest(path), InputError);
  std::ofstream(path) << "{\"format\": ";
  EXPECT_THROW(read_shard_manifest(path), InputError);
}

TEST(ShardManifest, ShardsOfTheWholeBenchmarkHaveNoProblems) {
  UAVCOVER_NEED_INSTANCE("p2.2.a");
  std::vector<ShardFolder> shards;
  for (int i = 1; i <= 3; ++i) shards.push_back(run_shard(nn_on_set(2), i, 3));
  for (const ShardFolder& shard : shards) {
    EXPECT_EQ(shard.manifest.status, "complete");
    EXPECT_EQ(shard.manifest.finished, shard.manifest.instances);
  }
  EXPECT_EQ(shards[0].manifest.instances.size() + shards[1].manifest.instances.size() +
                shards[2].manifest.instances.size(),
            33U);
  EXPECT_TRUE(shard_completeness_problems(shards).empty()) << joined(shard_completeness_problems(shards));
}

TEST(ShardManifest, AMissingOrDuplicatedShardIsNamed) {
  UAVCOVER_NEED_INSTANCE("p2.2.a");
  std::vector<ShardFolder> shards = {run_shard(nn_on_set(2), 1, 3), run_shard(nn_on_set(2), 3, 3)};
  EXPECT_EQ(only_problem(shards), "shard 2/3 is missing: no folder given holds it");

  shards.push_back(run_shard(nn_on_set(2), 2, 3));
  shards.push_back(shards[0]);
  shards.back().folder = "copy-of-shard-1";
  EXPECT_EQ(only_problem(shards), "shard 1/3 is given twice: shard-1 and copy-of-shard-1");
}

TEST(ShardManifest, AShardWithABadInstanceNamesTheShardAndTheInstance) {
  TempFolder data;
  write_chao_data(data.path(), {"p1.1.a", "p1.1.b", "p1.1.c"}, {"p1.1.d"});
  BenchmarkOptions options = nn_on_set(1);
  options.data_dir = data.path().string();
  // Catalogue order p1.1.a, p1.1.b, p1.1.c, p1.1.d (broken): shard 2/2 holds p1.1.b and p1.1.d.
  const ShardFolder first = run_shard(options, 1, 2);
  const ShardFolder second = run_shard(options, 2, 2);
  EXPECT_EQ(first.manifest.status, "complete");
  EXPECT_EQ(second.manifest.status, "failed");
  EXPECT_EQ(second.manifest.instances, (std::vector<std::string>{"p1.1.b", "p1.1.d"}));
  EXPECT_EQ(second.manifest.finished, std::vector<std::string>{"p1.1.b"});
  ASSERT_EQ(second.manifest.failures.size(), 2U);  // both runs of the broken file
  EXPECT_TRUE(second.manifest.failures[0].bad_input);
  EXPECT_NE(second.manifest.failures[0].error.find("p1.1.d.txt"), std::string::npos)
      << second.manifest.failures[0].error;
  EXPECT_EQ(second.runs.size(), 2U);  // p1.1.b's two runs still ran

  const auto problems = shard_completeness_problems({first, second});
  ASSERT_EQ(problems.size(), 2U) << joined(problems);
  EXPECT_EQ(problems[0].rfind("shard 2/2 (shard-2): p1.1.d run 1 failed: ", 0), 0U) << problems[0];
  EXPECT_NE(problems[0].find("p1.1.d.txt"), std::string::npos) << problems[0];

  // Without a failure list the first failure still stops the run, as before.
  options.shard = {2, 2};
  EXPECT_THROW(run_chao_benchmark(options), InputError);
}

TEST(ShardManifest, AShardThatNeverFinishedOrLostRowsIsRefused) {
  UAVCOVER_NEED_INSTANCE("p2.2.a");
  std::vector<ShardFolder> shards = {run_shard(nn_on_set(2), 1, 2), run_shard(nn_on_set(2), 2, 2)};
  // Killed by the scheduler: shard.json still says running.
  ShardFolder killed = shards[1];
  killed.manifest.status = "running";
  killed.runs.clear();
  auto problems = shard_completeness_problems({shards[0], killed});
  ASSERT_EQ(problems.size(), 1U) << joined(problems);
  EXPECT_NE(problems[0].find("shard 2/2 (shard-2) did not finish"), std::string::npos) << problems[0];
  EXPECT_NE(problems[0].find(killed.manifest.instances[0]), std::string::npos) << problems[0];

  // Stopped by Ctrl-C: every run is in runs.csv, but cut short.
  ShardFolder stopped = shards[1];
  finish_manifest(stopped.manifest, stopped.runs, {}, true);
  EXPECT_EQ(stopped.manifest.status, "interrupted");
  EXPECT_EQ(only_problem({shards[0], stopped}),
            "shard 2/2 (shard-2) was interrupted (Ctrl-C): its runs were cut short; run it again");

  // A row missing from runs.csv, and one that was never given to the shard.
  ShardFolder truncated = shards[1];
  const BenchmarkRun lost = truncated.runs.back();
  truncated.runs.pop_back();
  truncated.runs.push_back(shards[0].runs.front());
  problems = shard_completeness_problems({shards[0], truncated});
  ASSERT_EQ(problems.size(), 2U) << joined(problems);
  EXPECT_TRUE(mentions(problems, "shard 2/2 (shard-2): runs.csv holds " + shards[0].runs.front().instance +
                                     ", which shard.json does not list"))
      << joined(problems);
  EXPECT_TRUE(mentions(problems, "shard 2/2 (shard-2): runs.csv has no run 2 of " + lost.instance))
      << joined(problems);
}

TEST(ShardManifest, ShardsOfDifferentBenchmarksAreRefused) {
  UAVCOVER_NEED_INSTANCE("p2.2.a");
  const ShardFolder first = run_shard(nn_on_set(2), 1, 2);
  BenchmarkOptions other = nn_on_set(2);
  other.runs = 1;
  EXPECT_EQ(only_problem({first, run_shard(other, 2, 2)}),
            "shard 2/2 (shard-2) belongs to a different benchmark than shard 1/2 (shard-1): "
            "1 run(s) per instance, not 2");
}

TEST(ShardManifest, ShardsWithDifferentSolverParametersAreRefused) {
  testing::TempFolder dir;
  BenchmarkOptions options = two_tiny_instances(dir, "mmas-ls");
  const ShardFolder first = run_shard(options, 1, 2);
  EXPECT_EQ(first.manifest.parameters.at("stall_iterations"), 0);
  options.solver_options.mmas_ls.stall_iterations = 300;
  ShardFolder second = run_shard(options, 2, 2);
  EXPECT_EQ(only_problem({first, second}),
            "shard 2/2 (shard-2) belongs to a different benchmark than shard 1/2 (shard-1): "
            "solver parameters stall_iterations 300, not 0");
  // Kept through shard.json; a manifest from before parameters were kept is not judged on them.
  const auto path = dir.path() / "shard.json";
  std::ofstream(path) << shard_manifest_json(second.manifest);
  EXPECT_EQ(read_shard_manifest(path).parameters, second.manifest.parameters);
  second.manifest.parameters = nullptr;
  const auto problems = shard_completeness_problems({first, second});
  EXPECT_TRUE(problems.empty()) << joined(problems);
}

TEST(ShardManifest, ShardsFromDifferentFirstSeedsAreRefused) {
  testing::TempFolder dir;
  BenchmarkOptions options = two_tiny_instances(dir, "nn");
  const ShardFolder first = run_shard(options, 1, 2);
  options.first_seed = 2;
  const ShardFolder second = run_shard(options, 2, 2);
  EXPECT_EQ(second.runs.at(0).seed, 2U);
  EXPECT_EQ(only_problem({first, second}),
            "shard 2/2 (shard-2) belongs to a different benchmark than shard 1/2 (shard-1): "
            "first seed 2, not 1");
  // The first seed survives shard.json; a manifest written before it existed reads as seed 1.
  const auto path = dir.path() / "shard.json";
  std::ofstream(path) << shard_manifest_json(second.manifest);
  EXPECT_EQ(read_shard_manifest(path).first_seed, 2U);
  std::string old_format = shard_manifest_json(first.manifest);
  const auto at = old_format.find("\"first_seed\"");
  ASSERT_NE(at, std::string::npos);
  old_format.erase(at, old_format.find('\n', at) - at + 1);
  std::ofstream(path) << old_format;
  EXPECT_EQ(read_shard_manifest(path).first_seed, 1U);
}

}  // namespace
}  // namespace uavcover
