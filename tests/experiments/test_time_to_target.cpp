// The time-to-target figures of `benchmark chao` (issue 16's chart): each run's CPU time to the
// BKS, the curves' shares, ttt.csv and ttt.svg.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <unistd.h>

#include "experiments/chao_benchmark.h"
#include "experiments/time_to_target.h"
#include "tests/experiments/chao_fixture.h"

namespace uavcover {
namespace {

BenchmarkRun run_of(const std::string& instance, int run, std::optional<Score> bks, double cpu_s,
                    std::optional<double> bks_cpu_s) {
  BenchmarkRun result;
  result.instance = instance;
  result.run = run;
  result.solver = "fake";
  result.bks = bks;
  result.cpu_s = cpu_s;
  result.bks_cpu_s = bks_cpu_s;
  return result;
}

// Four instances with a BKS (three reached, at 0.01, 0.2 and 3 s; one never) and one without.
std::vector<BenchmarkRun> fake_runs() {
  return {run_of("p1.2.a", 1, 10, 0.5, 0.2), run_of("p1.2.b", 1, 10, 4.0, 3.0), run_of("p1.2.c", 1, 10, 0.02, 0.01),
          run_of("p1.2.d", 1, 10, 9.0, std::nullopt), run_of("p1.2.e", 1, std::nullopt, 1.0, std::nullopt)};
}

TEST(TimeToTarget, SharesCountRunsAtBksByEachTime) {
  const TimeToTargetCurve curve = time_to_target_curve(fake_runs(), "fake", "runs.csv");
  EXPECT_EQ(curve.runs, 4);  // the instance without a BKS is left out of the denominator
  EXPECT_EQ(curve.reached_cpu_s, (std::vector<double>{0.01, 0.2, 3.0}));
  EXPECT_DOUBLE_EQ(curve.longest_run_cpu_s, 9.0);
  EXPECT_DOUBLE_EQ(curve.share_at(0.001), 0.0);
  EXPECT_DOUBLE_EQ(curve.share_at(0.01), 0.25);  // reached at 0.01 counts at 0.01
  EXPECT_DOUBLE_EQ(curve.share_at(0.1), 0.25);
  EXPECT_DOUBLE_EQ(curve.share_at(0.2), 0.5);
  EXPECT_DOUBLE_EQ(curve.share_at(2.9), 0.5);
  EXPECT_DOUBLE_EQ(curve.share_at(100.0), 0.75);  // p1.2.d never reached it

  EXPECT_EQ(time_to_target_csv({curve}),
            "curve,cpu_s,runs_at_bks,runs,share_percent\n"
            "fake,0.010000,1,4,25.0000\n"
            "fake,0.200000,2,4,50.0000\n"
            "fake,3.000000,3,4,75.0000\n");
}

TEST(TimeToTarget, TheChartHasOneStepCurvePerEntryOnALogAxis) {
  const TimeToTargetCurve fake = time_to_target_curve(fake_runs(), "fake", "runs.csv");
  std::vector<BenchmarkRun> other_runs = fake_runs();
  for (BenchmarkRun& run : other_runs) run.bks_cpu_s = run.bks ? std::optional<double>(0.5) : std::nullopt;
  const TimeToTargetCurve other = time_to_target_curve(other_runs, "other", "runs.csv");
  const std::string svg = time_to_target_chart({fake, other}, "time to BKS");
  EXPECT_EQ(svg.rfind("<svg", 0), 0U);
  std::size_t paths = 0;
  for (std::size_t at = svg.find("class=\"series\""); at != std::string::npos; at = svg.find("class=\"series\"", at + 1))
    ++paths;
  EXPECT_EQ(paths, 2U) << svg;
  EXPECT_NE(svg.find("fake: 3/4"), std::string::npos);
  EXPECT_NE(svg.find("other: 4/4"), std::string::npos);
  EXPECT_NE(svg.find(">0.01<"), std::string::npos) << svg;  // decades on the time axis
  EXPECT_NE(svg.find("runs at the best-known score (%)"), std::string::npos);
}

TEST(TimeToTarget, RunsWithoutABksOrWithoutCpuTimesAreRefusedNamingTheFile) {
  std::vector<BenchmarkRun> no_bks = {run_of("p1.2.e", 1, std::nullopt, 1.0, std::nullopt)};
  try {
    (void)time_to_target_curve(no_bks, "nn", "out/runs.csv");
    FAIL() << "a folder without BKS gave a curve";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("out/runs.csv: no run has a best-known score"), std::string::npos)
        << error.what();
  }
  EXPECT_FALSE(has_time_to_target(no_bks));
  std::vector<BenchmarkRun> old = fake_runs();
  old[1].cpu_s.reset();
  EXPECT_THROW((void)time_to_target_curve(old, "nn", "out/runs.csv"), std::invalid_argument);
}

TEST(TimeToTarget, TheBenchmarkRecordsEachRunsCpuTimeToTheBks) {
  const auto root = std::filesystem::temp_directory_path() / ("uavcover-ttt-" + std::to_string(::getpid()));
  std::filesystem::remove_all(root);
  test_support::write_chao_data(root, {"p1.2.za", "p1.2.zb"});
  // The fixture's one reachable target scores 5: a BKS of 5 is reached, one of 7 is not.
  std::ofstream(root / "chao" / "bks.csv") << "instance,bks,proven_optimal,source\np1.2.za,5,yes,test\np1.2.zb,7,no,test\n";
  BenchmarkOptions options;
  options.sets = {1};
  options.solver = "mmas";
  options.solver_options.mmas.ants = 2;
  options.solver_options.mmas.iterations = 3;
  options.data_dir = root.string();
  const std::vector<BenchmarkRun> runs = run_chao_benchmark(options);
  std::filesystem::remove_all(root);
  ASSERT_EQ(runs.size(), 2U);
  for (const BenchmarkRun& run : runs) {
    ASSERT_TRUE(run.cpu_s.has_value()) << run.instance;
    EXPECT_GE(*run.cpu_s, 0.0);
  }
  ASSERT_EQ(runs[0].instance, "p1.2.za");
  ASSERT_TRUE(runs[0].bks_cpu_s.has_value());
  EXPECT_LE(*runs[0].bks_cpu_s, *runs[0].cpu_s);
  EXPECT_FALSE(runs[1].bks_cpu_s.has_value());
  // Written to runs.csv and read back: the curve is the same.
  const auto path = std::filesystem::temp_directory_path() / ("uavcover-ttt-" + std::to_string(::getpid()) + ".csv");
  std::ofstream(path) << benchmark_csv(runs);
  const std::vector<BenchmarkRun> back = read_benchmark_csv(path);
  std::filesystem::remove(path);
  EXPECT_EQ(benchmark_csv(back), benchmark_csv(runs));
  const TimeToTargetCurve curve = time_to_target_curve(back, "mmas", path.string());
  EXPECT_EQ(curve.runs, 2);
  EXPECT_EQ(curve.reached_cpu_s.size(), 1U);
}

}  // namespace
}  // namespace uavcover
