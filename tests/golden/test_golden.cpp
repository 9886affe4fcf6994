// The golden test: every solver's exact output on a fixed set of cases, recorded once and compared
// bit for bit afterwards. It guards refactors that must not change results (issues #13 and #14):
// routes, distances, scores, bounds, proof flags and the solver's own details (time figures
// excepted) have to come out exactly as recorded.
//
// Three groups, each with its own file in tests/data/golden/: tiny random instances (always run),
// ch150 rows and Chao instances (skipped without the benchmark data, see tests/benchmark_data.h).
// Every solution also passes the independent validator.
//
// Recording (only when a change is MEANT to alter results, and said so in its commit):
//   UAVCOVER_GOLDEN_RECORD=1 build/tests/golden/test_golden
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "instances/loader.h"
#include "models/instance.h"
#include "models/random.h"
#include "solvers/registry.h"
#include "tests/benchmark_data.h"
#include "validation/validator.h"

namespace uavcover {
namespace {

using nlohmann::json;

const std::filesystem::path kGoldenDir = std::filesystem::path(UAVCOVER_TEST_DATA_DIR) / "golden";

bool recording() {
  const char* value = std::getenv("UAVCOVER_GOLDEN_RECORD");
  return value != nullptr && std::string(value) == "1";
}

// Drops what depends on the clock: keys holding seconds ("..._s") or named after time.
json without_times(const json& value) {
  if (!value.is_object()) return value;
  json kept = json::object();
  for (const auto& [key, item] : value.items()) {
    const bool seconds = key.size() >= 2 && key.compare(key.size() - 2, 2, "_s") == 0;
    if (seconds || key.find("time") != std::string::npos) continue;
    kept[key] = without_times(item);
  }
  return kept;
}

struct GoldenCase {
  std::string id;      // unique within its group
  std::string solver;  // registry name
  Instance instance;
  SolverOptions options;
  Seed seed = 1;
};

json run_case(const GoldenCase& c) {
  const auto solver = make_solver(c.solver, c.options);
  Rng rng(c.seed);
  SolveContext context;
  context.seed = c.seed;
  context.rng = &rng;
  const std::clock_t started = std::clock();
  const SolveResult result = solver->solve(c.instance, context);
  // CPU seconds per case, so a slow case is seen (never asserted: speed is for the benchmarks).
  std::printf("%-40s %7.2f s CPU\n", c.id.c_str(), static_cast<double>(std::clock() - started) / CLOCKS_PER_SEC);

  const ValidationReport report = validate_solution(c.instance, claim(result.solution));
  EXPECT_TRUE(report.ok()) << c.id << ": " << report.summary();

  json routes = json::array();
  for (const Route& route : result.solution.routes) routes.push_back(route.targets);
  const SolutionFigures figures = uavcover::figures(c.instance, result.solution);
  json out;
  out["id"] = c.id;
  out["solver"] = c.solver;
  out["instance"] = c.instance.name();
  out["routes"] = routes;
  out["score"] = figures.score;
  out["distance"] = figures.total_distance;  // nlohmann writes doubles that read back exactly
  out["bound"] = result.stats.bound ? json(*result.stats.bound) : json(nullptr);
  out["optimal"] = result.stats.optimal;
  out["interrupted"] = result.stats.interrupted;
  out["iterations"] = result.stats.iterations;
  out["fleet_capped_to"] = result.stats.fleet_capped_to ? json(*result.stats.fleet_capped_to) : json(nullptr);
  out["details"] = without_times(result.stats.details);
  return out;
}

// Runs every case; records them, or compares each with its recorded twin field by field.
void check_group(const std::string& group, const std::vector<GoldenCase>& cases) {
  const std::filesystem::path file = kGoldenDir / (group + ".json");
  json actual = json::array();
  for (const GoldenCase& c : cases) actual.push_back(run_case(c));

  if (recording()) {
    std::filesystem::create_directories(kGoldenDir);
    std::ofstream(file) << actual.dump(1) << '\n';
    std::printf("recorded %zu cases in %s\n", cases.size(), file.string().c_str());
    return;
  }
  std::ifstream in(file);
  ASSERT_TRUE(in) << file << " is missing (UAVCOVER_GOLDEN_RECORD=1 records it)";
  const json expected = json::parse(in);
  ASSERT_EQ(expected.size(), actual.size()) << "the case list changed: " << file;
  int differing = 0;
  for (std::size_t i = 0; i < actual.size(); ++i) {
    const json& want = expected[i];
    const json& got = actual[i];
    ASSERT_EQ(want["id"], got["id"]) << "case " << i << " of " << file;
    for (const auto& [key, value] : want.items()) {
      if (got[key] != value) {
        ++differing;
        ADD_FAILURE() << got["id"].get<std::string>() << ": '" << key << "' was " << value.dump()
                      << ", now " << got[key].dump();
      }
    }
  }
  EXPECT_EQ(differing, 0);
}

// --- the tiny random group -------------------------------------------------------------------

Instance random_coordinates(Rng& rng, const std::string& name, int targets, int uavs, double range_factor,
                            bool closed, bool unit) {
  InstanceBuilder builder;
  builder.name(name);
  const Point start{rng.uniform() * 100.0, rng.uniform() * 100.0};
  builder.add_node(0, start, 0);
  for (int t = 1; t <= targets; ++t) {
    const Score score = unit ? 1 : static_cast<Score>(1 + rng.below(10));
    builder.add_node(t, Point{rng.uniform() * 100.0, rng.uniform() * 100.0}, score);
  }
  builder.add_node(targets + 1, closed ? start : Point{rng.uniform() * 100.0, rng.uniform() * 100.0}, 0);
  builder.closed_tours(closed);
  builder.fleet(uavs, 1.0);
  const Instance draft = builder.build();
  return draft.with_fleet(uavs, range_factor * draft.critical_distance());
}

// An explicit matrix, asymmetric and not metric: what no coordinate file gives.
Instance random_matrix(Rng& rng, const std::string& name, int targets, int uavs, double range) {
  const int n = targets + 2;
  InstanceBuilder builder;
  builder.name(name);
  for (int node = 0; node < n; ++node) {
    const bool target = node >= 1 && node <= targets;
    builder.add_node(node, target ? static_cast<Score>(1 + rng.below(5)) : 0);
  }
  DistanceMatrix matrix(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) matrix(i, j) = i == j ? 0.0 : 1.0 + std::floor(rng.uniform() * 40.0);
  }
  builder.distances(std::move(matrix));
  builder.closed_tours(false);
  builder.fleet(uavs, range);
  return builder.build();
}

SolverOptions small_budgets() {
  SolverOptions options;
  options.mmas.ants = 10;
  options.mmas.iterations = 30;
  options.mmas_ls.iterations = 40;
  return options;
}

std::vector<GoldenCase> tiny_cases() {
  std::vector<GoldenCase> cases;
  Rng rng(20261215);
  for (int i = 0; i < 40; ++i) {
    const std::string name = "tiny" + std::to_string(i);
    const int targets = 5 + static_cast<int>(rng.below(8));
    const int uavs = 1 + static_cast<int>(rng.below(3));
    Instance instance = i < 32 ? random_coordinates(rng, name, targets, uavs, 0.4 + 1.1 * rng.uniform(),
                                                    i % 2 == 0, i % 4 == 1)
                               : random_matrix(rng, name, targets, uavs, 30.0 + 60.0 * rng.uniform());
    for (const char* solver : {"nn", "mmas", "mmas-ls", "mip", "exact-dp"}) {
      cases.push_back({name + "/" + solver, solver, instance, small_budgets(), static_cast<Seed>(1 + i)});
    }
  }
  return cases;
}

TEST(Golden, TinyRandomInstances) { check_group("tiny", tiny_cases()); }

// --- ch150: the paper's rows, and subsamples the MIP proves ----------------------------------

Instance ch150(int uavs, const std::string& range, std::optional<int> subsample = {}, Seed subsample_seed = 1) {
  LoadOptions load;
  load.uavs = uavs;
  load.range = range;
  load.subsample = subsample;
  load.subsample_seed = subsample_seed;
  return load_instance("ch150", load);
}

std::string row_id(int uavs, const std::string& range) { return "ch150 m=" + std::to_string(uavs) + " FR=" + range; }

std::vector<GoldenCase> ch150_cases() {
  std::vector<GoldenCase> cases;
  const SolverOptions paper;  // Table 2's parameters are MMAS's defaults
  // NN on every row of Tables 3 and 4 and the FR = 2CD rows.
  for (int uavs : {1, 3, 5, 6, 7, 9, 11, 13}) {
    cases.push_back({row_id(uavs, "CD") + "/nn", "nn", ch150(uavs, "CD"), paper, 1});
  }
  for (int uavs : {1, 3, 5, 7, 9, 11, 13, 14}) {
    cases.push_back({row_id(uavs, "CD/2") + "/nn", "nn", ch150(uavs, "CD/2"), paper, 1});
  }
  for (int uavs : {1, 2, 3, 4}) cases.push_back({row_id(uavs, "2CD") + "/nn", "nn", ch150(uavs, "2CD"), paper, 1});
  // The paper's MMAS with Table 2's parameters in full on three rows.
  cases.push_back({row_id(5, "CD") + "/mmas", "mmas", ch150(5, "CD"), paper, 1});
  cases.push_back({row_id(9, "CD") + "/mmas", "mmas", ch150(9, "CD"), paper, 2});
  cases.push_back({row_id(3, "CD/2") + "/mmas", "mmas", ch150(3, "CD/2"), paper, 3});
  // mmas-ls with a fixed iteration count, long enough for the route pool to recombine.
  SolverOptions fixed = paper;
  fixed.mmas_ls.iterations = 150;
  for (int uavs : {1, 3, 5}) cases.push_back({row_id(uavs, "CD") + "/mmas-ls", "mmas-ls", ch150(uavs, "CD"), fixed, 1});
  cases.push_back({row_id(3, "CD/2") + "/mmas-ls", "mmas-ls", ch150(3, "CD/2"), fixed, 2});
  // The MIP on subsamples it proves, with both phases (score, then distance).
  const struct {
    int targets;
    int uavs;
    const char* range;
  } subsamples[] = {{12, 1, "CD"}, {15, 2, "CD"}, {18, 3, "CD/2"}, {14, 1, "2CD"}, {16, 3, "CD"}, {22, 4, "CD/2"}};
  Seed seed = 1;
  for (const auto& s : subsamples) {
    const Instance instance = ch150(s.uavs, s.range, s.targets, seed);
    const std::string id = instance.name() + " m=" + std::to_string(s.uavs) + " FR=" + s.range;
    cases.push_back({id + "/mip", "mip", instance, small_budgets(), seed});
    cases.push_back({id + "/mmas", "mmas", instance, small_budgets(), seed});
    ++seed;
  }
  return cases;
}

TEST(Golden, Ch150Rows) {
  UAVCOVER_NEED_INSTANCE("ch150");
  check_group("ch150", ch150_cases());
}

// --- Chao: 30 instances across the seven sets ------------------------------------------------

std::vector<GoldenCase> chao_cases() {
  // The MIP runs on the first twelve (sets 1-3, proven quickly); the heuristics on all.
  const char* names[] = {"p1.2.a", "p1.3.g", "p1.4.l", "p2.2.c", "p2.3.f", "p2.4.h", "p3.2.d", "p3.3.j",
                         "p3.4.n", "p1.2.r", "p2.2.k", "p3.3.t", "p4.2.a", "p4.3.e", "p4.4.j", "p4.2.t",
                         "p5.2.h", "p5.3.m", "p5.4.v", "p5.2.z", "p6.2.d", "p6.3.i", "p6.4.n", "p6.2.k",
                         "p7.2.b", "p7.3.f", "p7.4.k", "p7.2.t", "p5.3.b", "p7.4.o"};
  std::vector<GoldenCase> cases;
  int index = 0;
  for (const char* name : names) {
    const Instance instance = load_instance(name, LoadOptions{});
    const Seed seed = static_cast<Seed>(1 + index);
    cases.push_back({std::string(name) + "/nn", "nn", instance, small_budgets(), seed});
    cases.push_back({std::string(name) + "/mmas", "mmas", instance, small_budgets(), seed});
    cases.push_back({std::string(name) + "/mmas-ls", "mmas-ls", instance, small_budgets(), seed});
    if (index < 12) cases.push_back({std::string(name) + "/mip", "mip", instance, small_budgets(), seed});
    ++index;
  }
  return cases;
}

TEST(Golden, ChaoInstances) {
  UAVCOVER_NEED_INSTANCE("p1.2.a");
  check_group("chao", chao_cases());
}

}  // namespace
}  // namespace uavcover
