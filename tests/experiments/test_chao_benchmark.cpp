#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <unistd.h>

#include "experiments/chao_benchmark.h"
#include "instances/generator.h"
#include "instances/input_error.h"
#include "tests/benchmark_data.h"
#include "tests/experiments/chao_fixture.h"
#include "tests/temp_folder.h"

namespace uavcover {
namespace {

// Everything but the timing, which differs between runs.
std::vector<std::string> comparable(const std::vector<BenchmarkRun>& runs) {
  std::vector<std::string> rows;
  for (const BenchmarkRun& r : runs) {
    rows.push_back(r.instance + " " + std::to_string(r.order) + " " + std::to_string(r.run) + " " +
                   std::to_string(r.score) + " " + std::to_string(r.covered) + " " + std::to_string(r.distance) +
                   " " + (r.bks ? std::to_string(*r.bks) : "n/a"));
  }
  return rows;
}

TEST(ChaoBenchmark, ShardsAreDisjointAndTheirUnionIsTheWholeRun) {
  UAVCOVER_NEED_INSTANCE("p2.2.a");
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
  UAVCOVER_NEED_INSTANCE("p2.2.a");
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

TEST(ChaoBenchmark, ReportListsNewProofsAndEveryOpenInstancesTightestBound) {
  BenchmarkRun known = run_of("a", 0, 10);  // proven here, and in the BKS file
  known.optimal = true;
  known.bound = 10.0;
  BenchmarkRun fresh = run_of("b", 1, 10, false);  // proven here only
  fresh.optimal = true;
  BenchmarkRun loose = run_of("c", 2, 9, false);  // two runs: the report keeps the tighter bound
  loose.bound = 12.5;
  BenchmarkRun tight = loose;
  tight.run = 2;
  tight.score = 8;
  tight.bound = 11.0;
  BenchmarkRun heuristic = run_of("d", 3, 10);  // no bound at all: nothing to list
  const BenchmarkReport report = summarise_benchmark({known, fresh, loose, tight, heuristic});
  EXPECT_EQ(report.newly_proven, std::vector<std::string>{"b 10 (BKS 10)"});
  // The best score over the runs, the tightest bound over the runs.
  EXPECT_EQ(report.open_bounds, std::vector<std::string>{"c 9 <= 11 (BKS 10)"});
  const std::string text = benchmark_markdown(report, "mip");
  EXPECT_NE(text.find("Proven optimal here, not marked proven in the BKS file (1): b 10 (BKS 10)"), std::string::npos);
  EXPECT_NE(text.find("Not proven: best score <= tightest bound (1): c 9 <= 11 (BKS 10)"), std::string::npos);
  // A heuristic's report has neither list, even with bounds (its own are the trivial one).
  EXPECT_EQ(benchmark_markdown(summarise_benchmark({heuristic}), "mmas-ls").find("Not proven"), std::string::npos);
  EXPECT_EQ(benchmark_markdown(report, "mmas-ls").find("Not proven"), std::string::npos);
  EXPECT_EQ(benchmark_markdown(report, "mmas-ls").find("Proven optimal here"), std::string::npos);
  EXPECT_NE(benchmark_markdown(report, "exact-dp").find("Not proven"), std::string::npos);
}

// `benchmark --seed S --runs N` runs seeds S..S+N-1, so seeds can be run one at a time and still
// line up with a run of all of them.
TEST(ChaoBenchmark, RunsStartAtTheFirstSeed) {
  testing::TempFolder folder;
  test_support::write_chao_data(folder.path(), {"p1.2.za"});
  BenchmarkOptions options;
  options.sets = {1};
  options.solver = "mmas-ls";
  options.data_dir = folder.path().string();
  options.runs = 2;
  options.first_seed = 3;
  const auto runs = run_chao_benchmark(options);
  ASSERT_EQ(runs.size(), 2U);
  EXPECT_EQ(runs[0].run, 1);
  EXPECT_EQ(runs[0].seed, 3U);
  EXPECT_EQ(runs[1].run, 2);
  EXPECT_EQ(runs[1].seed, 4U);
  options.runs = 1;
  options.first_seed = 4;
  const auto alone = run_chao_benchmark(options);
  ASSERT_EQ(alone.size(), 1U);
  EXPECT_EQ(alone[0].seed, 4U);
  EXPECT_EQ(alone[0].score, runs[1].score);
  EXPECT_EQ(alone[0].distance, runs[1].distance);

  options.runs = 2;
  options.first_seed = std::numeric_limits<Seed>::max();
  EXPECT_THROW(run_chao_benchmark(options), std::invalid_argument);
}

TEST(ChaoBenchmark, ReportCountsRunsAtTheBksPerSeed) {
  BenchmarkRun a1 = run_of("a", 0, 10);
  BenchmarkRun a2 = run_of("a", 0, 9);
  a2.run = 2;
  a2.seed = 2;
  BenchmarkRun b1 = run_of("b", 1, 10);
  BenchmarkRun b2 = run_of("b", 1, 10);
  b2.run = 2;
  b2.seed = 2;
  BenchmarkRun no_bks = run_of("c", 2, 3);  // counted nowhere: nothing to reach
  no_bks.bks.reset();
  const BenchmarkReport report = summarise_benchmark({a1, a2, b1, b2, no_bks});
  EXPECT_EQ(report.per_seed, (std::vector<std::string>{"seed 1: 2 of 2", "seed 2: 1 of 2"}));
  EXPECT_NE(benchmark_markdown(report, "mmas-ls").find("Runs at the BKS, per seed (2): seed 1: 2 of 2, seed 2: 1 of 2"),
            std::string::npos);
  // One seed: the set table says it all.
  EXPECT_TRUE(summarise_benchmark({a1, b1}).per_seed.empty());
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

// A data folder with three generated Chao-format files named like set 2 (letters no real instance
// has, so a real BKS file elsewhere on the search path has no row for them).
class TinyChaoFolder {
 public:
  TinyChaoFolder() : root_(std::filesystem::temp_directory_path() / ("uavcover-tiny-chao-" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(root_);
    std::filesystem::create_directories(root_ / "chao" / "Set_21_234");
    int seed = 1;
    for (const char* name : {"p2.3.zx", "p2.2.zz", "p2.2.zy"}) {
      GeneratorSpec spec;
      spec.targets = 12;
      spec.seed = static_cast<Seed>(seed++);
      spec.scores = GeneratedScores::chao;
      const GeneratedPoints points = generate_points(spec);
      std::ofstream(root_ / "chao" / "Set_21_234" / (std::string(name) + ".txt"))
          << chao_text(points, 2, generated_critical_distance(points) / 2);
    }
  }
  ~TinyChaoFolder() { std::filesystem::remove_all(root_); }
  const std::filesystem::path& root() const { return root_; }

 private:
  std::filesystem::path root_;
};

TEST(ChaoBenchmark, RunsWithoutABksFileAndSaysSo) {
  const TinyChaoFolder folder;
  const ChaoCatalogue catalogue = load_chao_catalogue(folder.root().string());
  ASSERT_EQ(catalogue.entries.size(), 3U);
  EXPECT_EQ(catalogue.entries[0].name, "p2.2.zy");  // (set, m, letter) order
  EXPECT_EQ(catalogue.entries[2].name, "p2.3.zx");
  for (const ChaoEntry& entry : catalogue.entries) {
    EXPECT_FALSE(entry.bks.has_value()) << entry.name;
    EXPECT_EQ(entry.set, 2);
    EXPECT_GT(entry.reachable_score, 0);
  }

  BenchmarkOptions options;
  options.sets = {2};
  options.solver = "nn";
  options.data_dir = folder.root().string();
  const auto runs = run_chao_benchmark(options);
  ASSERT_EQ(runs.size(), 3U);
  const std::string csv = benchmark_csv(runs);
  EXPECT_NE(csv.find(",n/a,"), std::string::npos) << csv;
  const auto path = folder.root() / "runs.csv";
  std::ofstream(path) << csv;
  EXPECT_EQ(benchmark_csv(read_benchmark_csv(path)), csv);

  const BenchmarkReport report = summarise_benchmark(runs);
  EXPECT_TRUE(report.violations.empty());
  EXPECT_EQ(report.sets.back().instances_with_bks, 0);
  const std::string markdown = benchmark_markdown(report, "nn");
  EXPECT_NE(markdown.find("3 instances have no best-known score"), std::string::npos) << markdown;
  EXPECT_NE(markdown.find(" n/a | "), std::string::npos) << markdown;
}

TEST(ChaoBenchmark, UsesTheBksFileBesideTheInstances) {
  const TinyChaoFolder folder;
  std::ofstream(folder.root() / "chao" / "bks.csv")
      << "instance,bks,proven_optimal,source\np2.2.zz,1,unknown,test\np9.9.zz,5,yes,no such file\n";
  const ChaoCatalogue catalogue = load_chao_catalogue(folder.root().string());
  EXPECT_EQ(catalogue.bks_file, folder.root() / "chao" / "bks.csv");
  ASSERT_EQ(catalogue.entries.size(), 3U);
  EXPECT_FALSE(catalogue.entries[0].bks.has_value());  // p2.2.zy has no row
  EXPECT_EQ(catalogue.entries[1].bks, std::optional<Score>(1));
  EXPECT_FALSE(catalogue.entries[1].bks_proven);
}

TEST(ChaoBenchmark, AFolderWithoutChaoFilesIsSkippedOrNamedInTheError) {
  const TinyChaoFolder folder;
  std::filesystem::remove_all(folder.root() / "chao");
  if (!testing::missing_instance("p2.2.a")) {  // the real sets are further down the search path
    EXPECT_NE(load_chao_catalogue(folder.root().string()).root, folder.root());
    return;
  }
  try {
    load_chao_catalogue(folder.root().string());
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find((folder.root() / "chao" / "Set_*").string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("scripts/get-data"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace uavcover
