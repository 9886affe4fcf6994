#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>

#include "models/solution.h"
#include "reports/solution_json.h"
#include "tests/temp_folder.h"
#include "validation/solution_file.h"

namespace uavcover {
namespace {

// Targets carry source ids 101..105 (not their node indices) so that the id mapping is exercised;
// the base is id 100. Irrational distances make the round trip of doubles a real test.
Instance pentagon(int uavs, Distance range) {
  InstanceBuilder builder;
  builder.name("pentagon").source_path("/data/pentagon.txt").format(InstanceFormat::chao);
  builder.add_node(100, {0.0, 0.0}, 0);
  builder.add_node(101, {1.3, 0.2}, 3).add_node(102, {0.7, 1.9}, 5).add_node(103, {-1.1, 1.4}, 2);
  builder.add_node(104, {-1.6, -0.8}, 7).add_node(105, {0.4, -1.7}, 1);
  builder.add_node(100, {0.0, 0.0}, 0).fleet(uavs, range);
  return builder.build();
}

SolveResult result_with(std::vector<std::vector<NodeIndex>> routes) {
  SolveResult result;
  for (auto& targets : routes) result.solution.routes.push_back(Route{std::move(targets)});
  result.stats.time_s = 0.25;
  result.stats.iterations = 42;
  result.stats.details = {{"nodes", 17}};
  return result;
}

TEST(SolutionJson, WritesEveryField) {
  const Instance instance = pentagon(2, 9.0);
  SolveResult result = result_with({{1, 2}, {4, 5}});
  result.stats.bound = 18.0;
  result.stats.optimal = true;
  const nlohmann::json document =
      solution_to_json(instance, result, "mmas", {{"ants", 10}}, 12345);
  for (const char* key : {"instance", "source", "format", "targets", "uavs", "flight_range",
                          "critical_distance", "solver", "parameters", "seed", "routes", "route_lengths",
                          "covered", "coverage", "score", "total_score", "total_distance", "time_s",
                          "iterations", "bound", "optimal", "interrupted", "details", "validated"}) {
    EXPECT_TRUE(document.contains(key)) << key;
  }
  EXPECT_EQ(document["instance"], "pentagon");
  EXPECT_EQ(document["source"], "/data/pentagon.txt");
  EXPECT_EQ(document["format"], "chao");
  EXPECT_EQ(document["targets"], 5);
  EXPECT_EQ(document["uavs"], 2);
  EXPECT_EQ(document["solver"], "mmas");
  EXPECT_EQ(document["parameters"]["ants"], 10);
  EXPECT_EQ(document["seed"], 12345U);
  EXPECT_EQ(document["routes"], nlohmann::json::parse("[[101, 102], [104, 105]]"));
  EXPECT_EQ(document["covered"], 4);
  EXPECT_DOUBLE_EQ(document["coverage"].get<double>(), 0.8);
  EXPECT_EQ(document["score"], 3 + 5 + 7 + 1);
  EXPECT_EQ(document["total_score"], 18);
  const SolutionFigures figures = uavcover::figures(instance, result.solution);
  EXPECT_EQ(document["total_distance"].get<double>(), figures.total_distance);
  EXPECT_EQ(document["bound"], 18.0);
  EXPECT_TRUE(document["optimal"].get<bool>());
  EXPECT_FALSE(document["interrupted"].get<bool>());
  EXPECT_EQ(document["details"]["nodes"], 17);
  EXPECT_TRUE(document["validated"].get<bool>());
  EXPECT_TRUE(document["violations"].empty());
}

TEST(SolutionJson, UnknownBoundIsNull) {
  const nlohmann::json document = solution_to_json(pentagon(1, 9.0), result_with({{1}}), "nn", {}, 1);
  EXPECT_TRUE(document["bound"].is_null());
}

TEST(SolutionJson, InvalidSolutionsAreMarked) {
  // Route 1 revisits node 2 and the fleet has one UAV only.
  const nlohmann::json document =
      solution_to_json(pentagon(1, 9.0), result_with({{1, 2}, {2}}), "broken", {}, 1);
  EXPECT_FALSE(document["validated"].get<bool>());
  std::vector<std::string> kinds;
  for (const auto& violation : document["violations"]) kinds.push_back(violation["kind"]);
  // The solver side's figures count node 2 twice; the validator counts it once, so the claimed
  // covered and score are flagged too.
  EXPECT_EQ(kinds, (std::vector<std::string>{"too_many_routes", "duplicate_visit", "figure_mismatch",
                                             "figure_mismatch"}));
}

TEST(SolutionJson, NodesOutsideTheInstanceAreASolverBug) {
  EXPECT_THROW(solution_to_json(pentagon(1, 9.0), result_with({{1, 9}}), "buggy", {}, 1), std::logic_error);
}

TEST(SolutionJson, RoundTripsThroughTheReader) {
  const Instance instance = pentagon(3, 6.0);
  const SolveResult result = result_with({{5, 1}, {}, {3, 2}});
  const nlohmann::json document = solution_to_json(instance, result, "mmas", {}, 9);
  const std::string text = format_solution_json(document);
  EXPECT_EQ(nlohmann::json::parse(text), document);  // the pretty text loses nothing

  const SolutionFile file = parse_solution_json(text, "round-trip.json");
  EXPECT_EQ(file.instance, "pentagon");
  EXPECT_EQ(file.uavs, 3);
  EXPECT_EQ(file.flight_range, 6.0);
  EXPECT_EQ(file.seed, 9U);
  EXPECT_EQ(file.routes, (std::vector<std::vector<SourceId>>{{105, 101}, {}, {103, 102}}));
  std::vector<Violation> extra;
  const ClaimedSolution claimed = to_claimed(instance, file, extra);
  EXPECT_TRUE(extra.empty());
  ASSERT_EQ(claimed.routes.size(), result.solution.routes.size());
  for (std::size_t r = 0; r < claimed.routes.size(); ++r) {
    EXPECT_EQ(claimed.routes[r], result.solution.routes[r].targets);
  }
  // Doubles come back bit for bit.
  const SolutionFigures figures = uavcover::figures(instance, result.solution);
  EXPECT_EQ(file.total_distance, figures.total_distance);
  EXPECT_EQ(file.route_lengths, figures.route_lengths);

  const ValidationReport report = validate_solution_file(instance, file);
  EXPECT_TRUE(report.ok()) << report.summary();
}

TEST(SolutionJson, WrittenFileReadsBack) {
  const Instance instance = pentagon(2, 9.0);
  const testing::TempFolder folder;
  const std::filesystem::path path = folder.path() / "solution.json";
  write_solution_json(path, solution_to_json(instance, result_with({{4, 3}, {1}}), "nn", {}, 3));
  const SolutionFile file = read_solution_file(path);
  EXPECT_EQ(file.routes, (std::vector<std::vector<SourceId>>{{104, 103}, {101}}));
  EXPECT_TRUE(validate_solution_file(instance, file).ok());
}

TEST(SolutionJson, PrettyTextPutsEachRouteOnItsOwnLine) {
  const nlohmann::json document =
      solution_to_json(pentagon(2, 9.0), result_with({{1, 2}, {4}}), "nn", {}, 1);
  const std::string text = format_solution_json(document);
  EXPECT_NE(text.find("\n    [101,102],\n    [104]\n  ]"), std::string::npos) << text;
  EXPECT_TRUE(text.starts_with("{\n"));
  EXPECT_TRUE(text.ends_with("}\n"));
}

}  // namespace
}  // namespace uavcover
