// `uavcover report ttt DIR...`, and the time-to-target files of `benchmark chao` (issue 16's chart).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "tests/cli/cli_runner.h"
#include "tests/experiments/chao_fixture.h"

namespace uavcover {
namespace {

namespace fs = std::filesystem;
using testing::CliResult;
using testing::line_count;
using testing::quoted;
using testing::run_cli;
using testing::TempFolder;
using testing::read_text;

const char* kHeader =
    "order,instance,set,solver,run,seed,score,bks,bks_proven,reachable_score,covered,distance,time_s,interrupted,"
    "bound,optimal,gap_percent,cut_short,cpu_s,bks_cpu_s\n";

// A benchmark folder with one runs.csv row per (instance, score, bks, cpu_s, bks_cpu_s).
void write_runs(const fs::path& folder, const std::string& solver,
                const std::vector<std::tuple<std::string, int, std::string, std::string, std::string>>& rows) {
  fs::create_directories(folder);
  std::ofstream out(folder / "runs.csv");
  out << kHeader;
  int order = 0;
  for (const auto& [instance, score, bks, cpu, bks_cpu] : rows) {
    out << order++ << "," << instance << ",1," << solver << ",1,1," << score << "," << bks << ",no,20,3,12.5,0.1,no,,no,"
        << (bks == "n/a" ? "n/a" : "0.000000") << ",no," << cpu << "," << bks_cpu << "\n";
  }
}

TEST(CliReport, TimeToTargetOfSeveralFoldersOnOneChart) {
  TempFolder dir;
  write_runs(dir.path() / "nn", "nn", {{"p1.2.a", 10, "10", "0.001", "0.001"}, {"p1.2.b", 8, "10", "0.002", ""}});
  write_runs(dir.path() / "mmas", "mmas",
             {{"p1.2.a", 10, "10", "0.5", "0.05"}, {"p1.2.b", 10, "10", "2.5", "1.5"}});
  const CliResult result = run_cli("report ttt " + quoted(dir / "nn") + " " + quoted(dir / "mmas") + " --svg " +
                                       quoted(dir / "ttt.svg") + " --csv " + quoted(dir / "ttt.csv"),
                                   dir);
  ASSERT_EQ(result.status, 0) << result.err;
  EXPECT_NE(result.out.find("| nn    |    2 |      1 |"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("| mmas  |    2 |      2 |"), std::string::npos) << result.out;
  const std::string svg = read_text(dir / "ttt.svg");
  EXPECT_NE(svg.find("nn: 1/2"), std::string::npos);
  EXPECT_NE(svg.find("mmas: 2/2"), std::string::npos);
  EXPECT_EQ(read_text(dir / "ttt.csv"),
            "curve,cpu_s,runs_at_bks,runs,share_percent\n"
            "nn,0.001000,1,2,50.0000\n"
            "mmas,0.050000,1,2,50.0000\n"
            "mmas,1.500000,2,2,100.0000\n");
  // Two folders of one solver are told apart by their folders.
  const CliResult same = run_cli("report ttt " + quoted(dir / "mmas") + " " + quoted(dir / "mmas") + " --svg " +
                                     quoted(dir / "same.svg"),
                                 dir);
  ASSERT_EQ(same.status, 0) << same.err;
  EXPECT_NE(read_text(dir / "same.svg").find("mmas (" + (dir / "mmas") + "): 2/2"), std::string::npos);
}

TEST(CliReport, AFolderWithoutBksIsRefusedInOneLineAndNothingIsWritten) {
  TempFolder dir;
  write_runs(dir.path() / "good", "nn", {{"p1.2.a", 10, "10", "0.001", "0.001"}});
  write_runs(dir.path() / "no-bks", "nn", {{"p1.2.a", 10, "n/a", "0.001", ""}});
  const CliResult result = run_cli("report ttt " + quoted(dir / "good") + " " + quoted(dir / "no-bks") + " --svg " +
                                       quoted(dir / "ttt.svg"),
                                   dir);
  EXPECT_EQ(result.status, 2) << result.err;
  EXPECT_EQ(line_count(result.err), 1) << result.err;
  EXPECT_NE(result.err.find(dir / "no-bks/runs.csv" + ": no run has a best-known score"), std::string::npos)
      << result.err;
  EXPECT_FALSE(fs::exists(dir / "ttt.svg"));
}

TEST(CliReport, BenchmarkWritesTheChartWithABksAndANoteWithout) {
  TempFolder dir;
  test_support::write_chao_data(dir.path() / "data", {"p1.2.za", "p1.2.zb"});
  const CliResult with_bks = run_cli("benchmark chao --sets 1 --solver nn --quiet --data-dir " +
                                         quoted(dir / "data") + " --out " + quoted(dir / "with"),
                                     dir);
  ASSERT_EQ(with_bks.status, 0) << with_bks.err;
  EXPECT_NE(read_text(dir / "with/ttt.svg").find("nn: 2/2"), std::string::npos);
  EXPECT_NE(read_text(dir / "with/ttt.csv").find("nn,"), std::string::npos);

  fs::remove(dir.path() / "data" / "chao" / "bks.csv");
  // Into the same folder: the earlier run's chart must not stay behind as if it were this one's.
  const CliResult without = run_cli("benchmark chao --sets 1 --solver nn --quiet --data-dir " +
                                        quoted(dir / "data") + " --out " + quoted(dir / "with"),
                                    dir);
  ASSERT_EQ(without.status, 0) << without.err;
  EXPECT_NE(read_text(dir / "with/report.md").find("No time-to-target chart (ttt.svg): "), std::string::npos)
      << read_text(dir / "with/report.md");
  EXPECT_NE(read_text(dir / "with/report.md").find("no run has a best-known score"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "with/ttt.svg"));
  EXPECT_FALSE(fs::exists(dir / "with/ttt.csv"));
}

}  // namespace
}  // namespace uavcover
