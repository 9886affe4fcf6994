// What the uavcover binary writes, and refuses to write, under mistakes and faults: outputs that
// name an input or each other, two runs into one folder, unwritable folders, devices, and SIGINT
// during an experiment.
#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "cli_runner.h"
#include "tests/benchmark_data.h"

namespace uavcover {
namespace {

using testing::CliResult;
using testing::line_count;
using testing::quoted;
using testing::read_text;
using testing::run_cli;
using testing::TempFolder;
namespace fs = std::filesystem;


const std::string kTiny = std::string(UAVCOVER_TEST_DATA_DIR) + "/tsplib/euc_tiny.tsp";

const fs::path kSharedData = fs::path(UAVCOVER_SOURCE_DIR) / ".." / "shared" / "data";
bool shared_chao_data() { return fs::exists(kSharedData / "chao" / "bks.csv"); }
bool shared_ch150() { return fs::exists(kSharedData / "tsplib" / "ch150.tsp"); }

// ---- a run in the background, for signals and concurrency ----

class BackgroundRun {
 public:
  BackgroundRun(const std::vector<std::string>& arguments, const TempFolder& scratch)
      : out_(scratch / ".bg-stdout"), err_(scratch / ".bg-stderr") {
    pid_ = fork();
    if (pid_ == 0) {
      if (chdir(UAVCOVER_SOURCE_DIR) != 0) _exit(127);
      const int out = open(out_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      const int err = open(err_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      const int in = open("/dev/null", O_RDONLY);
      if (out < 0 || err < 0 || in < 0) _exit(127);
      dup2(out, 1);
      dup2(err, 2);
      dup2(in, 0);
      std::vector<char*> argv;
      std::string binary = UAVCOVER_BINARY;
      argv.push_back(binary.data());
      std::vector<std::string> copies = arguments;
      for (auto& argument : copies) argv.push_back(argument.data());
      argv.push_back(nullptr);
      execv(binary.c_str(), argv.data());
      _exit(127);
    }
  }
  BackgroundRun(const BackgroundRun&) = delete;
  BackgroundRun& operator=(const BackgroundRun&) = delete;
  ~BackgroundRun() {
    if (pid_ > 0 && status_ == kRunning) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
  }

  pid_t pid() const { return pid_; }
  void signal(int number) const { kill(pid_, number); }

  // The exit status (128 + signal when killed by one); -1 after `timeout_s`, the run then killed.
  int wait(double timeout_s) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (std::chrono::steady_clock::now() < end) {
      int raw = 0;
      if (waitpid(pid_, &raw, WNOHANG) == pid_) {
        status_ = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
        return status_;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    kill(pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
    status_ = -1;
    return status_;
  }

  std::string out() const { return read_text(out_); }
  std::string err() const { return read_text(err_); }

 private:
  static constexpr int kRunning = -2;
  std::string out_, err_;
  pid_t pid_ = -1;
  int status_ = kRunning;
};

// Waits until `path` exists and holds text (a folder lock names its holder), at most `timeout_s`.
bool wait_for_text(const fs::path& path, double timeout_s) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < end) {
    if (!read_text(path).empty()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

// Sends SIGINT to a run that fills `out` once it holds the folder's lock and has run `settle_ms`
// more, and returns its exit status.
int interrupt_when_running(BackgroundRun& run, const fs::path& out, int settle_ms, double timeout_s) {
  if (!wait_for_text(out / ".uavcover.lock", 30.0)) return -1;
  std::this_thread::sleep_for(std::chrono::milliseconds(settle_ms));
  run.signal(SIGINT);
  return run.wait(timeout_s);
}

// ---- an output that is an input, or another output (#18 item 3) ----

class CliSolveOutputOnInput : public ::testing::TestWithParam<std::string> {};

TEST_P(CliSolveOutputOnInput, RefusesToOverwriteTheInstanceFile) {
  TempFolder dir;
  const std::string input = dir / "in.tsp";
  fs::copy_file(kTiny, input);
  const std::string before = read_text(input);
  const CliResult result =
      run_cli("solve " + quoted(input) + " -m 1 -r CD --solver mmas --iterations 3 " + GetParam() + " " +
                  quoted(dir.path() / "." / "in.tsp"),
              dir);
  EXPECT_EQ(result.status, 2) << result.err;
  EXPECT_EQ(line_count(result.err), 1) << result.err;
  EXPECT_NE(result.err.find("refusing to overwrite an input"), std::string::npos) << result.err;
  EXPECT_EQ(read_text(input), before);
}

INSTANTIATE_TEST_SUITE_P(EveryOutputOption, CliSolveOutputOnInput, ::testing::Values("--json", "--svg", "--trace"),
                         [](const auto& option) { return option.param.substr(2); });

TEST(CliOutputs, SolveRefusesTwoOutputsIntoOneFile) {
  TempFolder dir;
  const CliResult result = run_cli("solve " + quoted(kTiny) + " -m 1 -r CD --json " + quoted(dir / "a.json") +
                                       " --svg " + quoted(dir.path() / "." / "a.json"),
                                   dir);
  EXPECT_EQ(result.status, 2) << result.err;
  EXPECT_EQ(line_count(result.err), 1) << result.err;
  EXPECT_NE(result.err.find("the same file as --json"), std::string::npos) << result.err;
  EXPECT_FALSE(fs::exists(dir.path() / "a.json"));
}

TEST(CliOutputs, CompareRefusesItsInstanceAsAnOutput) {
  TempFolder dir;
  const std::string input = dir / "in.tsp";
  fs::copy_file(kTiny, input);
  const std::string before = read_text(input);
  const CliResult result = run_cli("compare " + quoted(input) + " --subsample 2 --samples 1 -m 1 -r CD "
                                   "--solvers nn --quiet --svg " + quoted(input),
                                   dir);
  EXPECT_EQ(result.status, 2) << result.err;
  EXPECT_EQ(line_count(result.err), 1) << result.err;
  EXPECT_EQ(read_text(input), before);
}

TEST(CliOutputs, MergeRefusesToOverwriteAShardItReads) {
  if (!shared_chao_data()) GTEST_SKIP() << "needs ../shared/data/chao";
  TempFolder dir;
  for (const char* shard : {"1", "2"}) {
    const std::string folder = dir / ("s" + std::string(shard));
    ASSERT_EQ(run_cli("benchmark chao --sets 2 --solver nn --quiet --shard " + std::string(shard) + "/2 --out " +
                          quoted(folder),
                      dir)
                  .status,
              0);
  }
  const std::string before = read_text(dir / "s1/runs.csv");
  const CliResult result =
      run_cli("merge " + quoted(dir / "s1") + " " + quoted(dir / "s2") + " --out " + quoted(dir / "s1"), dir);
  EXPECT_EQ(result.status, 2) << result.err;
  EXPECT_EQ(line_count(result.err), 1) << result.err;
  EXPECT_NE(result.err.find("refusing to overwrite an input"), std::string::npos) << result.err;
  EXPECT_EQ(read_text(dir / "s1/runs.csv"), before);
}

// ---- devices are written in place (#18 item 4) ----

TEST(CliOutputs, ANullDeviceStaysADeviceAndAFullOneIsAClearError) {
  if (geteuid() != 0) GTEST_SKIP() << "needs root to make device nodes";
  TempFolder dir;
  const std::string null_device = dir / "null";
  const std::string full_device = dir / "full";
  if (mknod(null_device.c_str(), S_IFCHR | 0666, makedev(1, 3)) != 0 ||
      mknod(full_device.c_str(), S_IFCHR | 0666, makedev(1, 7)) != 0) {
    GTEST_SKIP() << "cannot make device nodes here";
  }
  const int probe = open(null_device.c_str(), O_WRONLY);
  if (probe < 0) GTEST_SKIP() << "device nodes are not usable in " << dir.path();
  close(probe);
  auto is_device = [](const std::string& path) {
    struct stat status {};
    return stat(path.c_str(), &status) == 0 && S_ISCHR(status.st_mode);
  };
  const CliResult null_run = run_cli("solve " + quoted(kTiny) + " -m 1 -r CD --json " + quoted(null_device) +
                                         " --svg " + quoted(null_device),
                                     dir);
  EXPECT_EQ(null_run.status, 0) << null_run.err;
  EXPECT_TRUE(is_device(null_device));
  const CliResult full_run = run_cli("solve " + quoted(kTiny) + " -m 1 -r CD --json " + quoted(full_device), dir);
  EXPECT_NE(full_run.status, 0);
  EXPECT_EQ(line_count(full_run.err), 1) << full_run.err;
  EXPECT_NE(full_run.err.find("No space left on device"), std::string::npos) << full_run.err;
  EXPECT_TRUE(is_device(full_device));
}

// ---- one run per output folder (#18 item 5) ----

TEST(CliOutputs, ABenchmarkIntoAFolderAnotherRunHoldsFailsAtOnce) {
  UAVCOVER_NEED_INSTANCE("p2.2.a");
  TempFolder dir;
  const fs::path out = dir.path() / "out";
  fs::create_directories(out);
  const int holder = open((out / ".uavcover.lock").c_str(), O_RDWR | O_CREAT, 0644);
  ASSERT_GE(holder, 0);
  ASSERT_EQ(flock(holder, LOCK_EX | LOCK_NB), 0);
  for (const std::string& command : {std::string("benchmark chao --sets 2 --solver nn --quiet"),
                                     std::string("reproduce --quick --table 3 --quiet")}) {
    const CliResult result = run_cli(command + " --out " + quoted(out), dir);
    EXPECT_EQ(result.status, 2) << command << ": " << result.err;
    EXPECT_EQ(line_count(result.err), 1) << result.err;
    EXPECT_NE(result.err.find("in use by another uavcover run"), std::string::npos) << result.err;
  }
  close(holder);
  EXPECT_FALSE(fs::exists(out / "runs.csv"));
}

TEST(CliOutputs, TwoConcurrentBenchmarksIntoOneFolderTheSecondFailsAtOnce) {
  if (!shared_chao_data()) GTEST_SKIP() << "needs ../shared/data/chao";
  TempFolder dir;
  const std::string out = dir / "out";
  BackgroundRun first({"benchmark", "chao", "--sets", "2", "--solver", "mmas", "--iterations", "100000000",
                       "--threads", "1", "--quiet", "--out", out},
                      dir);
  ASSERT_TRUE(wait_for_text(fs::path(out) / ".uavcover.lock", 30.0)) << first.err();
  const CliResult second = run_cli("benchmark chao --sets 2 --solver nn --quiet --out " + quoted(out), dir);
  EXPECT_EQ(second.status, 2) << second.err;
  EXPECT_EQ(line_count(second.err), 1) << second.err;
  EXPECT_NE(second.err.find("(process " + std::to_string(first.pid()) + ")"), std::string::npos) << second.err;
  first.signal(SIGINT);
  EXPECT_EQ(first.wait(60.0), 130) << first.err();
  // Every file comes from the first run: its solver in each. (Its MMAS runs of 10^8 iterations
  // never end on their own within the test; SIGINT stops them.)
  EXPECT_NE(read_text(out + "/runs.csv").find(",mmas,"), std::string::npos);
  EXPECT_EQ(read_text(out + "/runs.csv").find(",nn,"), std::string::npos);
  EXPECT_NE(read_text(out + "/report.md").find("solver mmas\n"), std::string::npos);
}

// ---- an unwritable output folder fails before the first run (#18 item 14) ----

TEST(CliOutputs, AnUnwritableOutputFolderFailsBeforeTheFirstRun) {
  TempFolder dir;
  const std::string bad = "/proc/uavcover-no-such-folder";
  const std::vector<std::string> commands = {
      "benchmark chao --sets 1-7 --solver nn --quiet --out " + bad,
      "reproduce --quick --quiet --out " + bad,
      "merge " + quoted(dir.path()) + " --out " + bad,
      "compare " + quoted(kTiny) + " --subsample 2 --samples 1 -m 1 -r CD --solvers nn --quiet --csv /proc/c.csv",
      "solve " + quoted(kTiny) + " -m 1 -r CD --json /proc/a.json",
  };
  for (const std::string& command : commands) {
    const CliResult result = run_cli(command, dir);
    EXPECT_EQ(result.status, 2) << command << ": " << result.err;
    EXPECT_EQ(line_count(result.err), 1) << command << ": " << result.err;
    EXPECT_EQ(result.out, "") << command;  // no run printed anything
  }
}

// ---- SIGINT during an experiment (#18 item 10) ----

// The values of one CSV column, by name.
std::vector<std::string> csv_column(const std::string& csv, const std::string& name) {
  std::vector<std::string> values;
  std::istringstream lines(csv);
  std::string line;
  std::getline(lines, line);
  std::vector<std::string> header;
  std::istringstream cells(line);
  for (std::string cell; std::getline(cells, cell, ',');) header.push_back(cell);
  const auto column = static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  while (std::getline(lines, line)) {
    std::vector<std::string> fields;
    std::istringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) fields.push_back(cell);
    values.push_back(column < fields.size() ? fields[column] : "<missing>");
  }
  return values;
}

int count(const std::vector<std::string>& values, const std::string& value) {
  return static_cast<int>(std::count(values.begin(), values.end(), value));
}

TEST(CliInterrupt, ABenchmarkStoppedBySigintExits130AndMarksItsRuns) {
  if (!shared_chao_data()) GTEST_SKIP() << "needs ../shared/data/chao";
  TempFolder dir;
  const std::string out = dir / "out";
  BackgroundRun run({"benchmark", "chao", "--sets", "2", "--solver", "mmas", "--iterations", "100000000", "--threads",
                     "1", "--quiet", "--out", out},
                    dir);
  ASSERT_EQ(interrupt_when_running(run, out, 500, 60.0), 130) << run.err();
  EXPECT_NE(run.err().find("INTERRUPTED"), std::string::npos) << run.err();
  const std::vector<std::string> cut_short = csv_column(read_text(out + "/runs.csv"), "cut_short");
  ASSERT_FALSE(cut_short.empty());
  EXPECT_EQ(cut_short.front(), "yes");  // the run in progress
  EXPECT_EQ(count(cut_short, "yes") + count(cut_short, "no"), static_cast<int>(cut_short.size()));
  EXPECT_EQ(read_text(out + "/report.md").rfind("INTERRUPTED", 0), 0U);
  EXPECT_NE(read_text(out + "/report.md").find("[cut short]"), std::string::npos);
  EXPECT_NE(read_text(out + "/gaps.svg").find("INTERRUPTED"), std::string::npos);
  EXPECT_NE(run.out().find("INTERRUPTED"), std::string::npos);
}

TEST(CliInterrupt, AReproductionStoppedBySigintExits130AndMarksItsTables) {
  if (!shared_ch150()) GTEST_SKIP() << "needs ../shared/data/tsplib/ch150.tsp";
  TempFolder dir;
  const std::string out = dir / "paper";
  // NN rows finish at once; the first MMAS run would take hours.
  BackgroundRun run({"reproduce", "--table", "3", "--runs", "2", "--threads", "1", "--iterations", "100000000",
                     "--quiet", "--out", out},
                    dir);
  ASSERT_EQ(interrupt_when_running(run, out, 1000, 120.0), 130) << run.err();
  EXPECT_NE(run.err().find("INTERRUPTED"), std::string::npos) << run.err();
  const std::string csv = read_text(out + "/runs.csv");
  const std::vector<std::string> cut_short = csv_column(csv, "cut_short");
  EXPECT_GE(count(cut_short, "yes"), 1) << csv;
  EXPECT_EQ(count(cut_short, "yes") + count(cut_short, "no"), static_cast<int>(cut_short.size())) << csv;
  for (const char* name : {"/table3.md", "/index.html", "/table3.svg"}) {
    EXPECT_NE(read_text(out + name).find("INTERRUPTED"), std::string::npos) << name;
  }
  EXPECT_NE(read_text(out + "/table3.md").find("[cut short]"), std::string::npos);
  EXPECT_NE(read_text(out + "/index.html").find("[cut short]"), std::string::npos);
}

TEST(CliInterrupt, ACompareStoppedBySigintExits130AndMarksItsRuns) {
  if (!shared_ch150()) GTEST_SKIP() << "needs ../shared/data/tsplib/ch150.tsp";
  TempFolder dir;
  BackgroundRun run({"compare", "ch150", "--subsample", "60", "--samples", "2", "-m", "2", "-r", "CD", "--solvers",
                     "nn,mmas", "--iterations", "100000000", "--threads", "1", "--quiet", "--csv", dir / "c.csv",
                     "--svg", dir / "c.svg"},
                    dir);
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  run.signal(SIGINT);
  ASSERT_EQ(run.wait(60.0), 130) << run.err();
  EXPECT_NE(run.err().find("INTERRUPTED"), std::string::npos) << run.err();
  const std::vector<std::string> cut_short = csv_column(read_text(dir / "c.csv"), "cut_short");
  EXPECT_EQ(cut_short.size(), 4U);
  EXPECT_GE(count(cut_short, "yes"), 1);
  EXPECT_NE(run.out().find("[cut short]"), std::string::npos) << run.out();
  EXPECT_NE(read_text(dir / "c.svg").find("INTERRUPTED"), std::string::npos);
}

// A misspelt solver failed only after the runs (reproduce ran 10 of them, benchmark chao all 54 of
// set 1) and left a folder holding only its lock file: it must fail before anything runs or exists.
TEST(CliExperimentOutputs, UnknownSolverFailsBeforeAnyRunAndLeavesNoFolder) {
  TempFolder dir;
  const std::string out = quoted(dir / "out");
  for (const std::string& command :
       {"reproduce --solvers mmas-lz --runs 1 --out " + out, "benchmark chao --solver mmas-lz --sets 1 --out " + out,
        "compare gen:uniform:12:1 -m 2 -r CD --samples 1 --solvers nn,mmas-lz --csv " + quoted(dir / "out.csv")}) {
    SCOPED_TRACE(command);
    const CliResult result = run_cli(command + " --quiet", dir);
    EXPECT_EQ(result.status, 2) << result.err;
    EXPECT_EQ(line_count(result.err), 1) << result.err;
    EXPECT_NE(result.err.find("unknown solver 'mmas-lz'"), std::string::npos) << result.err;
    EXPECT_FALSE(fs::exists(dir / "out")) << "left behind: " << (dir / "out");
    EXPECT_FALSE(fs::exists(dir / "out.csv"));
  }
}

}  // namespace
}  // namespace uavcover
