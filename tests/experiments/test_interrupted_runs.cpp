// Experiments whose stop flag (SIGINT in the CLI) was raised: every run that ended after it is marked
// cut short in each table, CSV and chart, and the outputs open with the INTERRUPTED banner.
#include <unistd.h>

#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "experiments/chao_benchmark.h"
#include "experiments/compare.h"
#include "experiments/reproduce.h"
#include "reports/csv.h"
#include "tests/text_file.h"

namespace uavcover {
namespace {

namespace fs = std::filesystem;

using testing::read_text;

const std::string kTiny = std::string(UAVCOVER_TEST_DATA_DIR) + "/tsplib/euc_tiny.tsp";

CompareOptions tiny_compare(const std::atomic<bool>* stop_flag) {
  CompareOptions options;
  options.instance = kTiny;
  options.load.uavs = 1;
  options.load.range = "CD";
  options.load.subsample = 2;
  options.samples = 2;
  options.solvers = {"nn", "exact-dp"};
  options.stop_flag = stop_flag;
  return options;
}

TEST(InterruptedCompare, EveryRunAfterTheStopRequestIsMarkedInEveryOutput) {
  const std::atomic<bool> stop{true};
  const CompareReport report = run_compare(tiny_compare(&stop));
  EXPECT_EQ(report.cut_short_runs, 4);
  for (const CompareSample& sample : report.samples) {
    for (const CompareCell& cell : sample.cells) EXPECT_TRUE(cell.cut_short) << cell.solver;
  }
  const std::string markdown = compare_markdown(report);
  EXPECT_EQ(markdown.rfind("INTERRUPTED", 0), 0U) << markdown;
  EXPECT_NE(markdown.find("exact-dp [cut short]"), std::string::npos) << markdown;
  const CsvTable csv = parse_csv(compare_csv(report), "compare.csv");
  ASSERT_EQ(csv.rows.size(), 4U);
  for (std::size_t row = 0; row < csv.rows.size(); ++row) EXPECT_EQ(csv.at(row, "cut_short"), "yes");
  EXPECT_NE(compare_gap_chart(report).find("INTERRUPTED"), std::string::npos);
}

TEST(InterruptedCompare, AnUninterruptedRunCarriesNoMark) {
  const std::atomic<bool> stop{false};
  const CompareReport report = run_compare(tiny_compare(&stop));
  EXPECT_EQ(report.cut_short_runs, 0);
  const std::string markdown = compare_markdown(report);
  EXPECT_EQ(markdown.find("INTERRUPTED"), std::string::npos);
  EXPECT_EQ(markdown.find("[cut short]"), std::string::npos);
  const CsvTable csv = parse_csv(compare_csv(report), "compare.csv");
  for (std::size_t row = 0; row < csv.rows.size(); ++row) EXPECT_EQ(csv.at(row, "cut_short"), "no");
}

BenchmarkRun benchmark_run(const std::string& name, int order, int set, bool cut_short) {
  BenchmarkRun run;
  run.order = order;
  run.instance = name;
  run.set = set;
  run.solver = "mmas-ls";
  run.score = 5;
  run.bks = 10;
  run.reachable_score = 20;
  run.cut_short = cut_short;
  return run;
}

TEST(InterruptedBenchmark, CutShortRunsAreMarkedInTheReportChartAndCsv) {
  const std::vector<BenchmarkRun> runs = {benchmark_run("p1.2.a", 0, 1, false), benchmark_run("p2.2.a", 1, 2, true)};
  const BenchmarkReport report = summarise_benchmark(runs);
  ASSERT_EQ(report.cut_short.size(), 1U);
  EXPECT_EQ(report.cut_short.front(), "p2.2.a run 1");
  const std::string markdown = benchmark_markdown(report, "mmas-ls");
  EXPECT_EQ(markdown.rfind("INTERRUPTED", 0), 0U) << markdown;
  EXPECT_NE(markdown.find("| 2 [cut short]"), std::string::npos) << markdown;
  EXPECT_NE(markdown.find("| all [cut short]"), std::string::npos) << markdown;
  EXPECT_EQ(markdown.find("| 1 [cut short]"), std::string::npos) << markdown;
  EXPECT_NE(benchmark_gap_chart(report, "mmas-ls").find("INTERRUPTED"), std::string::npos);

  const fs::path path = fs::temp_directory_path() / ("uavcover-cut-short-" + std::to_string(::getpid()) + ".csv");
  std::ofstream(path) << benchmark_csv(runs);
  const std::vector<BenchmarkRun> back = read_benchmark_csv(path);
  fs::remove(path);
  ASSERT_EQ(back.size(), 2U);
  EXPECT_FALSE(back[0].cut_short);
  EXPECT_TRUE(back[1].cut_short);

  const std::string clean = benchmark_markdown(summarise_benchmark({runs[0]}), "mmas-ls");
  EXPECT_EQ(clean.find("INTERRUPTED"), std::string::npos);
  EXPECT_EQ(clean.find("[cut short]"), std::string::npos);
}

TEST(InterruptedBenchmark, ARunsCsvWrittenBeforeTheColumnStillReads) {
  const std::string csv = benchmark_csv({benchmark_run("p1.2.a", 0, 1, false)});
  // The file as written before cut_short and the later cpu_s and bks_cpu_s columns: all three gone.
  const std::size_t header_end = csv.find('\n');
  const std::string old_header = csv.substr(0, csv.find(",cut_short"));
  std::string old_row = csv.substr(header_end + 1);
  for (int column = 0; column < 3; ++column) old_row = old_row.substr(0, old_row.rfind(','));
  const fs::path path = fs::temp_directory_path() / ("uavcover-old-runs-" + std::to_string(::getpid()) + ".csv");
  std::ofstream(path) << old_header << "\n" << old_row << "\n";
  const std::vector<BenchmarkRun> back = read_benchmark_csv(path);
  fs::remove(path);
  ASSERT_EQ(back.size(), 1U);
  EXPECT_FALSE(back[0].cut_short);
  EXPECT_FALSE(back[0].cpu_s.has_value());
  EXPECT_EQ(back[0].instance, "p1.2.a");
}

TEST(InterruptedReproduce, EveryRunAfterTheStopRequestIsMarkedInEveryTable) {
  if (!fs::exists(fs::path(UAVCOVER_SOURCE_DIR) / ".." / "shared" / "data" / "tsplib" / "ch150.tsp")) {
    GTEST_SKIP() << "needs ../shared/data/tsplib/ch150.tsp";
  }
  const fs::path out = fs::temp_directory_path() / ("uavcover-interrupted-reproduce-" + std::to_string(::getpid()));
  const std::atomic<bool> stop{true};
  ReproduceOptions options;
  options.tables = {3};
  options.quick = true;
  options.runs = 2;
  options.stop_flag = &stop;
  const std::string text = reproduce_paper(options, out.string());
  EXPECT_NE(text.find("INTERRUPTED"), std::string::npos);
  const CsvTable csv = read_csv_file(out / "runs.csv");
  ASSERT_FALSE(csv.rows.empty());
  for (std::size_t row = 0; row < csv.rows.size(); ++row) EXPECT_EQ(csv.at(row, "cut_short"), "yes");
  const std::string table = read_text(out / "table3.md");
  EXPECT_NE(table.find("INTERRUPTED"), std::string::npos);
  EXPECT_NE(table.find("[cut short]"), std::string::npos);
  EXPECT_NE(read_text(out / "index.html").find("INTERRUPTED"), std::string::npos);
  EXPECT_NE(read_text(out / "table3.svg").find("INTERRUPTED"), std::string::npos);
  fs::remove_all(out);
}

}  // namespace
}  // namespace uavcover
