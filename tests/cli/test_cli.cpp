// End-to-end tests of the uavcover binary: what a researcher types, what comes out. Tests that only
// need an instance use generated ones (gen:...), so they run without the benchmark data; those about
// ch150 or the Chao sets themselves skip when the data is not found (tests/benchmark_data.h).
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <nlohmann/json.hpp>

#include "cli_runner.h"
#include "instances/generator.h"
#include "instances/loader.h"
#include "tests/benchmark_data.h"
#include "tests/experiments/chao_fixture.h"
#include "validation/solution_file.h"

namespace uavcover {
namespace {

using testing::CliResult;
using testing::line_count;
using testing::quoted;
using testing::read_text;
using testing::run_cli;
using testing::TempFolder;
namespace fs = std::filesystem;


ValidationReport validate_file(const std::string& instance_spec, const std::string& json_path) {
  const SolutionFile file = read_solution_file(json_path);
  LoadOptions load;
  load.uavs = *file.uavs;
  char range[64];
  std::snprintf(range, sizeof range, "%.17g", *file.flight_range);
  load.range = range;
  return validate_solution_file(load_instance(instance_spec, load), file);
}

TEST(CliSolve, NearestNeighbourOnAGeneratedInstanceGivesAValidatedSolutionFile) {
  TempFolder dir;
  const CliResult result = run_cli("solve gen:clustered:149:4 --uavs 5 --range CD --solver nn --json " + quoted(dir / "nn.json") +
                                       " --svg " + quoted(dir / "nn.svg"),
                                   dir);
  ASSERT_EQ(result.status, 0) << result.err;
  EXPECT_NE(result.out.find("validated  yes"), std::string::npos);

  const ValidationReport report = validate_file("gen:clustered:149:4", dir / "nn.json");
  EXPECT_TRUE(report.ok()) << report.summary();
  const auto json = nlohmann::json::parse(read_text(dir / "nn.json"));
  EXPECT_EQ(json["instance"], "gen:clustered:149:4");
  EXPECT_EQ(json["uavs"], 5);
  EXPECT_EQ(json["solver"], "nn");
  EXPECT_EQ(json["covered"].get<int>(), report.covered);
  EXPECT_GT(report.covered, 0);
  EXPECT_LE(json["routes"].size(), 5U);
  // The summary reports the same coverage as the file.
  EXPECT_NE(result.out.find("(" + std::to_string(report.covered) + " of 149 targets)"), std::string::npos);
  const std::string svg = read_text(dir / "nn.svg");
  EXPECT_EQ(svg.rfind("<svg", 0), 0U);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
}

TEST(CliValidate, RejectsHandBrokenCopiesOfAGoodSolution) {
  TempFolder dir;
  ASSERT_EQ(run_cli("solve gen:uniform:150:2 --uavs 5 --range CD --json " + quoted(dir / "good.json"), dir).status, 0);
  EXPECT_EQ(run_cli("validate gen:uniform:150:2 " + quoted(dir / "good.json") + " -m 5 -r CD", dir).status, 0);

  auto json = nlohmann::json::parse(read_text(dir / "good.json"));
  auto write = [&](const std::string& name, const nlohmann::json& document) {
    std::ofstream(dir / name) << document.dump(1);
    return dir / name;
  };

  nlohmann::json duplicate = json;  // the first target of route 1 again in route 2
  duplicate["routes"][1].push_back(json["routes"][0][0]);
  CliResult result = run_cli("validate gen:uniform:150:2 " + quoted(write("duplicate.json", duplicate)) + " -m 5 -r CD", dir);
  EXPECT_EQ(result.status, 1);
  EXPECT_NE(result.out.find("duplicate_visit"), std::string::npos) << result.out;

  nlohmann::json unknown = json;
  unknown["routes"][0].push_back(9999);
  result = run_cli("validate gen:uniform:150:2 " + quoted(write("unknown.json", unknown)) + " -m 5 -r CD", dir);
  EXPECT_EQ(result.status, 1);
  EXPECT_NE(result.out.find("unknown_node"), std::string::npos) << result.out;

  nlohmann::json claimed = json;  // a figure that does not match the routes
  claimed["covered"] = json["covered"].get<int>() + 1;
  result = run_cli("validate gen:uniform:150:2 " + quoted(write("claimed.json", claimed)) + " -m 5 -r CD", dir);
  EXPECT_EQ(result.status, 1);
  EXPECT_NE(result.out.find("figure_mismatch"), std::string::npos) << result.out;

  // The same routes against a much shorter range break it.
  result = run_cli("validate gen:uniform:150:2 " + quoted(dir / "good.json") + " -m 5 --range 0.25CD", dir);
  EXPECT_EQ(result.status, 1);
  EXPECT_NE(result.out.find("over_range"), std::string::npos) << result.out;
}

struct BadInputCase {
  std::string name;
  std::string arguments;
  std::string expected_in_error;
};

// Names the case by its command line in test output.
void PrintTo(const BadInputCase& input, std::ostream* out) { *out << input.arguments; }

class CliBadInput : public ::testing::TestWithParam<BadInputCase> {};

TEST_P(CliBadInput, OneLineErrorExitTwoAndNoOutputFile) {
  TempFolder dir;
  const std::string json = dir / "out.json";
  const CliResult result = run_cli(GetParam().arguments + " --json " + quoted(json), dir);
  EXPECT_EQ(result.status, 2) << result.err;
  EXPECT_EQ(line_count(result.err), 1) << result.err;
  EXPECT_NE(result.err.find(GetParam().expected_in_error), std::string::npos) << result.err;
  EXPECT_TRUE(result.out.empty()) << result.out;
  EXPECT_FALSE(fs::exists(json));
  for (const auto& entry : fs::directory_iterator(dir.path())) {
    EXPECT_EQ(entry.path().filename().string().rfind('.', 0), 0U) << "left behind: " << entry.path();
  }
}

INSTANTIATE_TEST_SUITE_P(
    Inputs, CliBadInput,
    ::testing::Values(
        BadInputCase{"UnknownName", "solve no-such-instance --uavs 1 --range 10", "no-such-instance"},
        BadInputCase{"MissingFile", "solve tests/data/missing-file.tsp --uavs 1 --range 10", "missing-file.tsp"},
        BadInputCase{"TruncatedCoordinates", "solve tests/data/malformed/truncated_coords.tsp --uavs 1 --range 10", "truncated_coords.tsp:"},
        BadInputCase{"NanCoordinate", "solve tests/data/malformed/nan_coordinate.tsp --uavs 1 --range 10", "nan_coordinate.tsp:"},
        BadInputCase{"BinaryGarbage", "solve tests/data/malformed/binary_garbage.tsp --uavs 1 --range 10", "binary_garbage.tsp"},
        BadInputCase{"UnknownFormat", "solve tests/data/malformed/unknown_format.txt --uavs 1 --range 10", "unknown_format.txt"},
        BadInputCase{"TruncatedChao", "solve tests/data/malformed/chao_truncated.txt", "chao_truncated.txt:"},
        BadInputCase{"ZeroUavs", "solve gen:uniform:20:1 --uavs 0 --range CD", "--uavs"},
        BadInputCase{"NegativeRange", "solve gen:uniform:20:1 --uavs 2 --range -5", "range"},
        BadInputCase{"ZeroRange", "solve gen:uniform:20:1 --uavs 2 --range 0", "range"},
        BadInputCase{"NanRange", "solve gen:uniform:20:1 --uavs 2 --range nan", "range"},
        BadInputCase{"MissingUavs", "solve gen:uniform:20:1 --range CD", "--uavs"},
        BadInputCase{"MissingRange", "solve gen:uniform:20:1 --uavs 2", "--range"},
        BadInputCase{"UnknownSolver", "solve gen:uniform:20:1 --uavs 2 --range CD --solver magic", "unknown solver"},
        BadInputCase{"RhoOutOfRange", "solve gen:uniform:20:1 --uavs 2 --range CD --solver mmas --rho 1.5", "--rho"},
        BadInputCase{"NoAnts", "solve gen:uniform:20:1 --uavs 2 --range CD --solver mmas --ants 0", "--ants"},
        BadInputCase{"UnknownOption", "solve gen:uniform:20:1 --uavs 2 --range CD --uavs-typo 3", "uavs-typo"},
        // Issue 18, item 17: these became seed 18446744073709551615 or "no time limit".
        BadInputCase{"NegativeSeed", "solve gen:uniform:20:1 --uavs 2 --range CD --seed -1", "--seed"},
        BadInputCase{"SeedTwoToThe64", "solve gen:uniform:20:1 --uavs 2 --range CD --seed 18446744073709551616", "--seed"},
        BadInputCase{"SeedTooLargeInExponentForm", "solve gen:uniform:20:1 --uavs 2 --range CD --seed 1e23", "--seed"},
        BadInputCase{"FractionalSeed", "solve gen:uniform:20:1 --uavs 2 --range CD --seed 1.5", "--seed"},
        BadInputCase{"NegativeTimeLimit", "solve gen:uniform:20:1 --uavs 2 --range CD --time-limit -1", "--time-limit"},
        BadInputCase{"NanTimeLimit", "solve gen:uniform:20:1 --uavs 2 --range CD --time-limit nan", "--time-limit"},
        BadInputCase{"InfiniteTimeLimit", "solve gen:uniform:20:1 --uavs 2 --range CD --time-limit inf", "--time-limit"},
        BadInputCase{"NegativeSubsampleSeed", "solve gen:uniform:20:1 --subsample 5 --subsample-seed -1 --uavs 2 --range CD",
                     "--subsample-seed"},
        BadInputCase{"NanRho", "solve gen:uniform:20:1 --uavs 2 --range CD --solver mmas --rho nan", "--rho"},
        BadInputCase{"UavsBeyondInt", "solve gen:uniform:20:1 --uavs 2147483648 --range CD", "--uavs"},
        // Issue 18, item 16: these ended in std::bad_alloc (exit 1) or an out-of-memory kill.
        BadInputCase{"BillionAnts", "solve gen:uniform:20:1 --uavs 2 --range CD --solver mmas --ants 1e9", "--ants 1000000000"},
        BadInputCase{"BillionPerturbations", "solve gen:uniform:20:1 --uavs 2 --range CD --solver mmas-ls --perturbations 1e9",
                     "--perturbations 1000000000"},
        // Issue 18, item 15: a FIFO or a device as the instance was "no such file" or blocked.
        BadInputCase{"DeviceAsInstance", "solve /dev/zero --uavs 2 --range CD", "/dev/zero: is a character device"}),
    [](const ::testing::TestParamInfo<BadInputCase>& param_info) { return param_info.param.name; });

// Issue 18, item 8: validate took the fleet from the file under test and never compared the instance.
TEST(CliValidate, FleetAndInstanceComeFromTheCommandLineNeverTheFile) {
  UAVCOVER_NEED_INSTANCE("p2.3.k");
  UAVCOVER_NEED_INSTANCE("ch150");
  TempFolder dir;
  ASSERT_EQ(run_cli("solve p2.3.k --solver nn --json " + quoted(dir / "p.json"), dir).status, 0);
  CliResult result = run_cli("validate p2.3.k " + quoted(dir / "p.json"), dir);  // Chao: the file's m and tmax
  EXPECT_EQ(result.status, 0) << result.out << result.err;
  const auto json = nlohmann::json::parse(read_text(dir / "p.json"));
  auto write = [&](const std::string& name, const nlohmann::json& document) {
    std::ofstream(dir / name) << document.dump(1);
    return dir / name;
  };

  // One route per reachable target, claiming as many UAVs: it passed with a score above the BKS.
  const Instance instance = load_instance("p2.3.k", {});
  nlohmann::json fleet = json;
  fleet["routes"] = nlohmann::json::array();
  for (const NodeIndex target : instance.reachable_targets()) {
    fleet["routes"].push_back(nlohmann::json::array({instance.source_id(target)}));
  }
  fleet["uavs"] = fleet["routes"].size();
  for (const char* claim : {"covered", "score", "total_distance", "route_lengths"}) fleet.erase(claim);
  ASSERT_GT(fleet["routes"].size(), 3U);
  result = run_cli("validate p2.3.k " + quoted(write("fleet.json", fleet)), dir);
  EXPECT_EQ(result.status, 1) << result.out;
  EXPECT_NE(result.out.find("the file claims " + std::to_string(fleet["uavs"].get<int>()) + " UAVs, the instance has 3"),
            std::string::npos)
      << result.out;
  EXPECT_NE(result.out.find("too_many_routes"), std::string::npos) << result.out;

  nlohmann::json range = json;  // a range that lets every target pass
  range["flight_range"] = 1e9;
  result = run_cli("validate p2.3.k " + quoted(write("range.json", range)), dir);
  EXPECT_EQ(result.status, 1) << result.out;
  EXPECT_NE(result.out.find("the file claims flight range 1000000000"), std::string::npos) << result.out;

  // A file for another instance, checked against ch150 with a fleet given.
  result = run_cli("validate ch150 " + quoted(dir / "p.json") + " --uavs 3 --range CD", dir);
  EXPECT_EQ(result.status, 1) << result.out;
  EXPECT_NE(result.out.find("the file is for instance p2.3.k, it is checked against ch150"), std::string::npos)
      << result.out;
}

TEST(CliValidate, TsplibNeedsTheFleetOnTheCommandLine) {
  UAVCOVER_NEED_INSTANCE("ch150");
  TempFolder dir;
  ASSERT_EQ(run_cli("solve ch150 --uavs 2 --range CD --json " + quoted(dir / "a.json"), dir).status, 0);
  CliResult result = run_cli("validate ch150 " + quoted(dir / "a.json"), dir);
  EXPECT_EQ(result.status, 2);
  EXPECT_NE(result.err.find("--uavs is required"), std::string::npos) << result.err;
  EXPECT_EQ(run_cli("validate ch150 " + quoted(dir / "a.json") + " --uavs 2 --range CD", dir).status, 0);
  result = run_cli("validate ch150 " + quoted(dir / "a.json") + " --uavs 3 --range CD", dir);
  EXPECT_EQ(result.status, 1);
  EXPECT_NE(result.out.find("the file claims 2 UAVs, the instance has 3"), std::string::npos) << result.out;

  // A subsample round trip passes with the same subsample, and says what is missing without it.
  ASSERT_EQ(run_cli("solve ch150 --subsample 20 --subsample-seed 3 --uavs 2 --range CD --json " + quoted(dir / "s.json"),
                    dir)
                .status,
            0);
  EXPECT_EQ(
      run_cli("validate ch150 " + quoted(dir / "s.json") + " --subsample 20 --subsample-seed 3 --uavs 2 --range CD", dir)
          .status,
      0);
  result = run_cli("validate ch150 " + quoted(dir / "s.json") + " --uavs 2 --range CD", dir);
  EXPECT_EQ(result.status, 1);
  EXPECT_NE(result.out.find("for instance ch150-k20s3"), std::string::npos) << result.out;
}

// Issue 18, items 1, 13 and 15 through the command line: exit 2, one line naming the file.
TEST(CliValidate, HostileSolutionFilesExitTwoNamingTheFile) {
  TempFolder dir;
  const std::string deep = dir / "deep.json";
  std::ofstream(deep) << "{\"instance\":\"ch150\",\"routes\":[],\"x\":" << std::string(150000, '[')
                      << std::string(150000, ']') << "}";
  const std::string overflow = dir / "overflow.json";
  std::ofstream(overflow) << "{\"instance\": \"ch150\",\n\"routes\": [],\n\"flight_range\": 1e400}\n";
  const std::string fifo = dir / "fifo.json";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const std::vector<std::pair<std::string, std::string>> cases = {
      {deep, deep + ":1: malformed JSON: arrays and objects nested deeper than 64 levels"},
      {overflow, overflow + ":3: malformed JSON: number overflow"},
      {fifo, fifo + ": is a FIFO"},
      {dir.path().string(), dir.path().string() + ": is a directory, not a solution file"},
      {"/dev/zero", "/dev/zero: is a character device"},
  };
  for (const auto& [path, expected] : cases) {
    const CliResult result = run_cli("validate gen:uniform:20:1 " + quoted(path) + " --uavs 2 --range CD", dir);
    EXPECT_EQ(result.status, 2) << path << ": " << result.err;
    EXPECT_EQ(line_count(result.err), 1) << result.err;
    EXPECT_NE(result.err.find(expected), std::string::npos) << result.err;
  }
}
// The options that read the paper's gaps (docs/mmas.md, docs/formats.md).
INSTANTIATE_TEST_SUITE_P(
    Readings, CliBadInput,
    ::testing::Values(
        BadInputCase{"UnknownDistances", "solve gen:uniform:20:1 --uavs 2 --range CD --distances round", "--distances"},
        BadInputCase{"RoundedExplicitMatrix",
                     "solve tests/data/tsplib/explicit_full_matrix.tsp --uavs 1 --range 10 --distances floor",
                     "explicit_full_matrix.tsp"},
        BadInputCase{"ContradictingDistances", "solve gen:uniform:20:1 --uavs 2 --range CD --tsplib-distances --distances ceil",
                     "--tsplib-distances"},
        BadInputCase{"UnknownDeposit", "solve gen:uniform:20:1 --uavs 2 --range CD --solver mmas --deposit best", "--deposit"},
        BadInputCase{"AllAntsEveryAnt",
                     "solve gen:uniform:20:1 --uavs 2 --range CD --solver mmas --deposit all-ants --pheromone-update every-ant",
                     "--deposit all-ants"},
        BadInputCase{"UnknownNnRule", "solve gen:uniform:20:1 --uavs 2 --range CD --nn-rule literal", "--nn-rule"}),
    [](const ::testing::TestParamInfo<BadInputCase>& param_info) { return param_info.param.name; });

TEST(CliSolve, MissingOutputFolderFailsBeforeSolving) {
  TempFolder dir;
  const CliResult result = run_cli("solve gen:uniform:20:1 --uavs 2 --range CD --json " + quoted(dir / "no/such/folder/a.json"), dir);
  EXPECT_EQ(result.status, 2);
  EXPECT_NE(result.err.find("does not exist"), std::string::npos) << result.err;
  EXPECT_TRUE(result.out.empty());
}

TEST(CliSolve, ChaoFileUsesItsOwnFleet) {
  UAVCOVER_NEED_INSTANCE("p2.3.k");
  TempFolder dir;
  const CliResult result = run_cli("solve p2.3.k --json " + quoted(dir / "p.json"), dir);
  ASSERT_EQ(result.status, 0) << result.err;
  const auto json = nlohmann::json::parse(read_text(dir / "p.json"));
  EXPECT_EQ(json["uavs"], 3);
  EXPECT_TRUE(validate_file("p2.3.k", dir / "p.json").ok());
}

TEST(CliSolve, TimeLimitReturnsTheBestSoFarValidated) {
  TempFolder dir;
  const CliResult result = run_cli("solve gen:uniform:150:3 --uavs 5 --range CD --solver mmas --iterations 100000000 "
                                   "--time-limit 0.5 --quiet --json " + quoted(dir / "m.json"),
                                   dir);
  ASSERT_EQ(result.status, 0) << result.err;
  const auto json = nlohmann::json::parse(read_text(dir / "m.json"));
  EXPECT_TRUE(json["interrupted"].get<bool>());
  EXPECT_LT(json["iterations"].get<long long>(), 100000000);
  EXPECT_TRUE(validate_file("gen:uniform:150:3", dir / "m.json").ok());
}

TEST(CliSolve, TraceHasARowPerIteration) {
  TempFolder dir;
  const CliResult result = run_cli("solve gen:uniform:150:3 --uavs 3 --range CD --solver mmas --iterations 7 --ants 10 --trace " +
                                       quoted(dir / "t.csv"),
                                   dir);
  ASSERT_EQ(result.status, 0) << result.err;
  const std::string csv = read_text(dir / "t.csv");
  EXPECT_EQ(line_count(csv), 1 + 7);
  EXPECT_EQ(csv.rfind("iteration,", 0), 0U);
}

TEST(CliInfo, PrintsCriticalDistanceAndReachableTargets) {
  UAVCOVER_NEED_INSTANCE("ch150");
  TempFolder dir;
  const CliResult result = run_cli("info ch150 --range CD/2", dir);
  ASSERT_EQ(result.status, 0) << result.err;
  EXPECT_NE(result.out.find("CD         1554.636415"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("reachable  60 of 149"), std::string::npos) << result.out;
}

// The plumbing on a generated instance (the paper's ch150 itself: tests/experiments/test_reproduce.cpp).
TEST(CliReproduce, QuickTable3EndToEnd) {
  TempFolder dir;
  const CliResult result = run_cli("reproduce --quick --table 3 --quiet --instance gen:uniform:150:1 --out " +
                                       quoted(dir / "paper"),
                                   dir);
  ASSERT_EQ(result.status, 0) << result.err;
  EXPECT_NE(result.out.find("Table 3 (FR = CD"), std::string::npos) << result.out;
  for (const char* name : {"table3.md", "table3.svg", "runs.csv", "index.html"}) {
    EXPECT_TRUE(fs::exists(dir.path() / "paper" / name)) << name;
  }
  const std::string html = read_text(dir / "paper/index.html");
  EXPECT_NE(html.find("<svg"), std::string::npos);
  EXPECT_NE(html.find("</html>"), std::string::npos);
}

// The shard and merge plumbing of the readings sweep (the merge's equality with the unsharded sweep
// on ch150: tests/experiments/test_reproduce.cpp).
TEST(CliReproduce, ReadingsShardsMergeAndAMissingShardIsRefusedWithoutAFolder) {
  TempFolder dir;
  const std::string sweep = "reproduce --readings default,nn-rule=nearest-then-home,alpha=0 --runs 1 --iterations 2 "
                            "--ants 3 --threads 1 --quiet --instance gen:uniform:150:1 ";
  ASSERT_EQ(run_cli(sweep + "--out " + quoted(dir / "whole"), dir).status, 0);
  for (const char* shard : {"1", "2"}) {
    const CliResult result =
        run_cli(sweep + "--shard " + shard + "/2 --out " + quoted(dir / (std::string("shard") + shard)), dir);
    ASSERT_EQ(result.status, 0) << result.err;
  }
  const CliResult merged = run_cli(
      sweep + "--merge " + quoted(dir / "shard1") + " " + quoted(dir / "shard2") + " --out " + quoted(dir / "merged"),
      dir);
  ASSERT_EQ(merged.status, 0) << merged.err;
  EXPECT_EQ(read_text(dir / "merged/readings_rows.csv"), read_text(dir / "whole/readings_rows.csv"));
  EXPECT_EQ(read_text(dir / "merged/readings.svg"), read_text(dir / "whole/readings.svg"));

  const CliResult missing = run_cli(sweep + "--merge " + quoted(dir / "shard1") + " --out " + quoted(dir / "m2"), dir);
  EXPECT_EQ(missing.status, 2);
  EXPECT_EQ(line_count(missing.err), 1) << missing.err;
  EXPECT_NE(missing.err.find("shard 2/2 is missing"), std::string::npos) << missing.err;
  EXPECT_FALSE(fs::exists(dir / "m2"));
  const CliResult too_many = run_cli(sweep + "--shard 4/4 --out " + quoted(dir / "s4"), dir);
  EXPECT_EQ(too_many.status, 2);
  EXPECT_NE(too_many.err.find("holds no reading"), std::string::npos) << too_many.err;
  EXPECT_FALSE(fs::exists(dir / "s4"));
  EXPECT_EQ(run_cli("reproduce --quick --shard 1/2 --out " + quoted(dir / "t"), dir).status, 2);
}

TEST(CliCompare, HeuristicsAgainstTheExactOracleOnTinySubsamples) {
  TempFolder dir;
  const CliResult result = run_cli("compare gen:uniform:100:5 --subsample 8 --samples 4 --uavs 2 --range CD --solvers nn,exact-dp "
                                   "--quiet --csv " + quoted(dir / "c.csv") + " --svg " + quoted(dir / "c.svg"),
                                   dir);
  ASSERT_EQ(result.status, 0) << result.err;
  EXPECT_NE(result.out.find("reached optimum"), std::string::npos) << result.out;
  EXPECT_EQ(line_count(read_text(dir / "c.csv")), 1 + 4 * 2);
  EXPECT_EQ(read_text(dir / "c.svg").rfind("<svg", 0), 0U);
}

TEST(CliBenchmark, ShardsMergeIntoTheWholeReport) {
  UAVCOVER_NEED_INSTANCE("p2.2.a");
  TempFolder dir;
  ASSERT_EQ(run_cli("benchmark chao --sets 2 --solver nn --quiet --out " + quoted(dir / "whole"), dir).status, 0);
  for (int i = 1; i <= 3; ++i) {
    const std::string shard = std::to_string(i) + "/3";
    ASSERT_EQ(run_cli("benchmark chao --sets 2 --solver nn --quiet --shard " + shard + " --out " +
                          quoted(dir / ("shard" + std::to_string(i))),
                      dir)
                  .status,
              0);
  }
  const CliResult merged = run_cli("merge " + quoted(dir / "shard1") + " " + quoted(dir / "shard2") + " " +
                                       quoted(dir / "shard3") + " --out " + quoted(dir / "merged"),
                                   dir);
  ASSERT_EQ(merged.status, 0) << merged.err;
  // Times differ run to run; everything before the time columns must be identical.
  auto strip_times = [](const std::string& csv) {
    std::string result;
    std::istringstream lines(csv);
    for (std::string line; std::getline(lines, line);) {
      std::vector<std::string> fields;
      std::istringstream cells(line);
      for (std::string cell; std::getline(cells, cell, ',');) fields.push_back(cell);
      fields.resize(20);   // getline drops an empty last field
      fields.at(12) = "";  // time_s
      fields.at(18) = "";  // cpu_s
      fields.at(19) = "";  // bks_cpu_s
      for (const auto& field : fields) result += field + ",";
      result += "\n";
    }
    return result;
  };
  EXPECT_EQ(strip_times(read_text(dir / "merged/runs.csv")), strip_times(read_text(dir / "whole/runs.csv")));
  EXPECT_TRUE(fs::exists(dir.path() / "merged" / "gaps.svg"));
  EXPECT_TRUE(fs::exists(dir.path() / "merged" / "ttt.svg"));
}

TEST(CliGenerate, SameSeedSameBytesOtherSeedOtherFile) {
  TempFolder dir;
  for (const char* name : {"a.tsp", "b.tsp"}) {
    ASSERT_EQ(run_cli(std::string("generate --targets 200 --layout clustered --seed 9 --out ") + quoted(dir / name), dir)
                  .status,
              0);
  }
  ASSERT_EQ(run_cli("generate --targets 200 --layout clustered --seed 10 --out " + quoted(dir / "c.tsp"), dir).status, 0);
  EXPECT_EQ(read_text(dir / "a.tsp"), read_text(dir / "b.tsp"));
  EXPECT_NE(read_text(dir / "a.tsp"), read_text(dir / "c.tsp"));
  // Byte for byte what the inline name gen:clustered:200:9 reads.
  EXPECT_EQ(read_text(dir / "a.tsp"), generated_tsplib_text(parse_generator_name("gen:clustered:200:9")));
}

// The file `generate` writes and the inline gen: name are the same instance: solving both with the
// same seed gives the same routes.
TEST(CliGenerate, InlineNameSolvesLikeTheGeneratedFile) {
  TempFolder dir;
  ASSERT_EQ(run_cli("generate --targets 60 --layout grid --base corner --seed 2 --out " + quoted(dir / "g.tsp"), dir).status,
            0);
  ASSERT_EQ(run_cli("solve " + quoted(dir / "g.tsp") + " --uavs 2 --range CD --solver mmas --iterations 20 --quiet --json " +
                        quoted(dir / "file.json"),
                    dir)
                .status,
            0);
  const CliResult inline_run = run_cli(
      "solve gen:grid:60:2:corner --uavs 2 --range CD --solver mmas --iterations 20 --quiet --json " + quoted(dir / "inline.json"),
      dir);
  ASSERT_EQ(inline_run.status, 0) << inline_run.err;
  const auto from_file = nlohmann::json::parse(read_text(dir / "file.json"));
  const auto from_name = nlohmann::json::parse(read_text(dir / "inline.json"));
  EXPECT_EQ(from_file["routes"], from_name["routes"]);
  EXPECT_EQ(from_name["instance"], "gen:grid:60:2:corner");
  EXPECT_EQ(run_cli("validate gen:grid:60:2:corner " + quoted(dir / "inline.json") + " --uavs 2 --range CD", dir).status, 0);
}

TEST(CliGenerate, InfoDescribesAnInlineGeneratedInstance) {
  TempFolder dir;
  const CliResult result = run_cli("info gen:uniform:1000:7 --range CD", dir);
  ASSERT_EQ(result.status, 0) << result.err;
  EXPECT_NE(result.out.find("instance   gen:uniform:1000:7"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("targets    1000 "), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("reachable  1000 of 1000"), std::string::npos) << result.out;
}

TEST(CliGenerate, ChaoFormatCarriesItsFleetAndScores) {
  TempFolder dir;
  ASSERT_EQ(run_cli("generate --targets 40 --scores chao --uavs 3 --range CD/2 --seed 5 --out " + quoted(dir / "t.txt"), dir)
                .status,
            0);
  const CliResult result = run_cli("solve " + quoted(dir / "t.txt") + " --solver nn --json " + quoted(dir / "t.json"), dir);
  ASSERT_EQ(result.status, 0) << result.err;
  const auto json = nlohmann::json::parse(read_text(dir / "t.json"));
  EXPECT_EQ(json["uavs"], 3);
  EXPECT_TRUE(validate_file(dir / "t.txt", dir / "t.json").ok());
}

// The cases of CliBadInput, for a command that writes with --out instead of --json.
class CliGenerateBadInput : public ::testing::TestWithParam<BadInputCase> {};

TEST_P(CliGenerateBadInput, OneLineErrorExitTwoAndNoFile) {
  TempFolder dir;
  const CliResult result = run_cli(GetParam().arguments + " --out " + quoted(dir / "x.tsp"), dir);
  EXPECT_EQ(result.status, 2) << result.err;
  EXPECT_EQ(line_count(result.err), 1) << result.err;
  EXPECT_NE(result.err.find(GetParam().expected_in_error), std::string::npos) << result.err;
  EXPECT_FALSE(fs::exists(dir / "x.tsp"));
}

INSTANTIATE_TEST_SUITE_P(
    Inputs, CliGenerateBadInput,
    ::testing::Values(BadInputCase{"ZeroTargets", "generate --targets 0", "--targets"},
                      BadInputCase{"UnknownLayout", "generate --targets 5 --layout spiral", "layout"},
                      BadInputCase{"UnknownBase", "generate --targets 5 --base middle", "base"},
                      BadInputCase{"ScoresInTsplib", "generate --targets 5 --scores chao --format tsplib", "--format chao"},
                      BadInputCase{"UnknownFormat", "generate --targets 5 --format csv", "--format"},
                      BadInputCase{"BadRange", "generate --targets 5 --format chao --range -1", "range"},
                      // The checked parser of every numeric option (issue 18, item 17), here too.
                      BadInputCase{"NegativeSeed", "generate --targets 5 --seed=-1", "--seed"},
                      BadInputCase{"SeedTwoToThe64", "generate --targets 5 --seed 18446744073709551616", "--seed"},
                      BadInputCase{"TooManyTargets", "generate --targets 100001", "--targets"},
                      BadInputCase{"ZeroUavs", "generate --targets 5 --format chao --uavs 0", "--uavs"}),
    [](const ::testing::TestParamInfo<BadInputCase>& param_info) { return param_info.param.name; });

TEST(CliGenerate, BadInlineNamesAreOneLineErrors) {
  TempFolder dir;
  for (const char* spec : {"gen:uniform:10", "gen:spiral:10:1", "gen:uniform:-3:1", "gen:uniform:10:x", "gen:grid:10:1:top"}) {
    const CliResult result = run_cli(std::string("solve ") + spec + " --uavs 1 --range CD", dir);
    EXPECT_EQ(result.status, 2) << spec;
    EXPECT_EQ(line_count(result.err), 1) << result.err;
    EXPECT_NE(result.err.find(spec), std::string::npos) << result.err;
  }
}

TEST(CliData, VerifyAcceptsGoodFilesAndNamesABadOne) {
  TempFolder dir;
  fs::create_directories(dir.path() / "d" / "tsplib");
  ASSERT_EQ(run_cli("generate --targets 30 --out " + quoted(dir / "d/tsplib/g30.tsp"), dir).status, 0);
  CliResult result = run_cli("data verify " + quoted(dir / "d"), dir);
  EXPECT_EQ(result.status, 0) << result.err;
  EXPECT_NE(result.out.find("1 TSPLIB files"), std::string::npos) << result.out;

  std::ofstream(dir / "d/tsplib/broken.tsp") << "NAME: broken\nTYPE: TSP\nDIMENSION: 3\nEDGE_WEIGHT_TYPE: EUC_2D\n"
                                                 "NODE_COORD_SECTION\n1 0 0\n2 1\n";
  result = run_cli("data verify " + quoted(dir / "d"), dir);
  EXPECT_EQ(result.status, 1);
  EXPECT_NE(result.err.find("broken.tsp:"), std::string::npos) << result.err;

  // A "ch150.tsp" that is not the real ch150 is caught by its target count and CD.
  fs::remove(dir / "d/tsplib/broken.tsp");
  fs::rename(dir / "d/tsplib/g30.tsp", dir / "d/tsplib/ch150.tsp");
  result = run_cli("data verify " + quoted(dir / "d"), dir);
  EXPECT_EQ(result.status, 1);
  EXPECT_NE(result.err.find("ch150 must have 149 targets"), std::string::npos) << result.err;

  EXPECT_EQ(run_cli("data verify " + quoted(dir / "no-such"), dir).status, 2);
}

TEST(CliData, VerifyChecksTheRealBenchmark) {
  UAVCOVER_NEED_INSTANCE("ch150");
  UAVCOVER_NEED_INSTANCE("p4.2.a");
  const fs::path root = resolve_instance_path("ch150", "").parent_path().parent_path();
  TempFolder dir;
  const CliResult result = run_cli("data verify " + quoted(root.string()), dir);
  EXPECT_EQ(result.status, 0) << result.err;
  EXPECT_NE(result.out.find("(ch150 checked), 387 Chao files"), std::string::npos) << result.out;
}

TEST(CliBenchmark, MergeRefusesAShardWithABadInstanceAndAMissingShard) {
  TempFolder dir;
  // Catalogue order p1.1.a, p1.1.b, p1.1.c, p1.1.d: shard 2/2 holds p1.1.b and the truncated p1.1.d.
  test_support::write_chao_data(dir.path() / "data", {"p1.1.a", "p1.1.b", "p1.1.c"}, {"p1.1.d"});
  const std::string common = "benchmark chao --sets 1 --solver nn --quiet --data-dir " + quoted(dir / "data");
  const CliResult first = run_cli(common + " --shard 1/2 --out " + quoted(dir / "s1"), dir);
  ASSERT_EQ(first.status, 0) << first.err;
  fs::create_directories(dir.path() / "s2");
  std::ofstream(dir.path() / "s2" / "report.md") << "a report an earlier run left\n";
  const CliResult second = run_cli(common + " --shard 2/2 --out " + quoted(dir / "s2"), dir);
  EXPECT_EQ(second.status, 2) << second.err;
  EXPECT_NE(second.err.find("1 of 2 run(s) failed, first: p1.1.d run 1: "), std::string::npos) << second.err;
  EXPECT_NE(second.err.find("p1.1.d.txt"), std::string::npos) << second.err;
  EXPECT_FALSE(fs::exists(dir.path() / "s2" / "report.md"));  // no report of a part as the whole
  EXPECT_NE(read_text(dir / "s2/shard.json").find("\"status\": \"failed\""), std::string::npos);

  const CliResult merged = run_cli("merge " + quoted(dir / "s1") + " " + quoted(dir / "s2") + " --out " +
                                       quoted(dir / "merged"),
                                   dir);
  EXPECT_EQ(merged.status, 2) << merged.err;
  EXPECT_NE(merged.err.find("uavcover: merge: shard 2/2 (" + dir / "s2" + "): p1.1.d run 1 failed: "),
            std::string::npos)
      << merged.err;
  EXPECT_NE(merged.err.find("refusing to merge"), std::string::npos) << merged.err;
  EXPECT_FALSE(fs::exists(dir.path() / "merged"));

  const CliResult alone = run_cli("merge " + quoted(dir / "s1") + " --out " + quoted(dir / "merged"), dir);
  EXPECT_EQ(alone.status, 2) << alone.err;
  EXPECT_NE(alone.err.find("uavcover: merge: shard 2/2 is missing"), std::string::npos) << alone.err;
  EXPECT_FALSE(fs::exists(dir.path() / "merged"));

  // A folder without shard.json (not written by a benchmark) is refused too.
  fs::remove(dir.path() / "s1" / "shard.json");
  const CliResult unknown = run_cli("merge " + quoted(dir / "s1") + " --out " + quoted(dir / "merged"), dir);
  EXPECT_EQ(unknown.status, 2) << unknown.err;
  EXPECT_NE(unknown.err.find("shard.json: missing"), std::string::npos) << unknown.err;
}

}  // namespace
}  // namespace uavcover
