#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "experiments/chao_benchmark.h"

namespace uavcover {
namespace {

// Everything but the timing, which differs between runs.
std::vector<std::string> comparable(const std::vector<BenchmarkRun>& runs) {
  std::vector<std::string> rows;
  for (const BenchmarkRun& r : runs) {
    rows.push_back(r.instance + " " + std::to_string(r.order) + " " + std::to_string(r.run) + " " +
                   std::to_string(r.score) + " " + std::to_string(r.covered) + " " + std::to_string(r.distance) +
                   " " + std::to_string(r.bks));
  }
  return rows;
}

TEST(ChaoBenchmark, ShardsAreDisjointAndTheirUnionIsTheWholeRun) {
  BenchmarkOptions options;
  options.sets = {2};
  options.solver = "nn";
  const auto whole = run_chao_benchmark(options);
  ASSERT_EQ(whole.size(), 33U);  // set 2 has 33 instances

  std::vector<std::vector<BenchmarkRun>> shards;
  std::size_t total = 0;
  for (int i = 1; i <= 4; ++i) {
    options.shard = {i, 4};
    shards.push_back(run_chao_benchmark(options));
    total += shards.back().size();
  }
  EXPECT_EQ(total, whole.size());
  const auto merged = merge_benchmark_runs(shards);
  EXPECT_EQ(comparable(merged), comparable(whole));
  EXPECT_EQ(benchmark_markdown(summarise_benchmark(merged), "nn").substr(0, 200),
            benchmark_markdown(summarise_benchmark(whole), "nn").substr(0, 200));

  // A shard given twice is refused.
  shards.push_back(shards.front());
  EXPECT_THROW(merge_benchmark_runs(shards), std::invalid_argument);
}

TEST(ChaoBenchmark, CsvRoundTripKeepsEveryField) {
  BenchmarkOptions options;
  options.sets = {2};
  options.solver = "nn";
  options.shard = {1, 5};
  const auto runs = run_chao_benchmark(options);
  const auto path = std::filesystem::temp_directory_path() / "uavcover-benchmark-roundtrip.csv";
  std::ofstream(path) << benchmark_csv(runs);
  const auto back = read_benchmark_csv(path);
  std::filesystem::remove(path);
  EXPECT_EQ(comparable(back), comparable(runs));
  EXPECT_EQ(benchmark_csv(back), benchmark_csv(runs));
}

// A run of instance `name` in set 1 with BKS 10 (proven or not) and a trivial bound of 20.
BenchmarkRun run_of(const std::string& name, int order, Score score, bool bks_proven = true) {
  BenchmarkRun run;
  run.order = order;
  run.instance = name;
  run.set = 1;
  run.score = score;
  run.bks = 10;
  run.bks_proven = bks_proven;
  run.reachable_score = 20;
  return run;
}

TEST(ChaoBenchmark, SummaryFlagsResultsAboveAProvenOptimum) {
  const BenchmarkRun fine = run_of("a", 0, 10);
  const BenchmarkRun impossible = run_of("b", 1, 11);
  const BenchmarkRun improved = run_of("c", 2, 12, false);
  const BenchmarkReport report = summarise_benchmark({fine, impossible, improved});
  ASSERT_EQ(report.violations.size(), 1U);
  EXPECT_NE(report.violations[0].find("b run 1"), std::string::npos);
  ASSERT_EQ(report.improvements.size(), 1U);
  EXPECT_EQ(report.sets.back().label, "all");
  EXPECT_EQ(report.sets.back().reached_bks, 3);
  EXPECT_DOUBLE_EQ(gap_percent(9, 10), 10.0);
  EXPECT_DOUBLE_EQ(gap_percent(0, 0), 0.0);
}

TEST(ChaoBenchmark, SummaryFlagsBoundsAndOptimaBelowTheBks) {
  BenchmarkRun exact = run_of("a", 0, 10);
  exact.bound = 10.0;
  exact.optimal = true;
  BenchmarkRun low_bound = run_of("b", 1, 8);
  low_bound.bound = 9.0;
  BenchmarkRun low_optimum = run_of("c", 2, 9);
  low_optimum.optimal = true;
  BenchmarkRun open = run_of("d", 3, 9);
  open.bound = 11.0;
  const BenchmarkReport report = summarise_benchmark({exact, low_bound, low_optimum, open});
  ASSERT_EQ(report.violations.size(), 2U);
  EXPECT_NE(report.violations[0].find("b run 1: bound 9 below the BKS 10"), std::string::npos);
  EXPECT_NE(report.violations[1].find("c run 1: proven optimum 9 below the BKS 10"), std::string::npos);
  EXPECT_EQ(report.sets.back().proven, 2);
  EXPECT_EQ(report.sets.back().proven_equal_bks, 1);
  EXPECT_NE(benchmark_markdown(report, "mip").find("2 (1 = proven BKS)"), std::string::npos);
  // Shares are printed with two decimals, so 383 of 387 never reads as 99.0%.
  EXPECT_NE(benchmark_markdown(report, "mip").find("1 (25.00%)"), std::string::npos);
}

TEST(ChaoBenchmark, ParsesSetsAndShards) {
  EXPECT_EQ(parse_set_list("all").size(), 7U);
  EXPECT_EQ(parse_set_list("4-6,1"), (std::vector<int>{1, 4, 5, 6}));
  EXPECT_THROW(parse_set_list("8"), std::invalid_argument);
  EXPECT_THROW(parse_set_list("1a"), std::invalid_argument);
  EXPECT_THROW(parse_set_list(""), std::invalid_argument);
  EXPECT_EQ(parse_shard("2/5").index, 2);
  EXPECT_THROW(parse_shard("0/5"), std::invalid_argument);
  EXPECT_THROW(parse_shard("6/5"), std::invalid_argument);
  EXPECT_THROW(parse_shard("1-5"), std::invalid_argument);
}

}  // namespace
}  // namespace uavcover
