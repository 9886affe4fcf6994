// Scale (issue 14): what grows with the number of targets n on generated uniform instances
// (gen:uniform:N:1, base at the centre, 10 UAVs, a range at which a UAV serves about 1% of n).
//   BM_Load/N               read the TSPLIB text and build the instance (distances on demand)
//   BM_NeighbourLists/N     the k-d tree and the 32 nearest targets of every node
//   BM_NnWithLists/N        NN with the lists (what `solve --solver nn` does above 2 000 targets)
//   BM_NnFullScan/N         NN scanning every target at every step: the baseline for the lists
// scripts/bench-scale times the CLI steps end to end; docs/performance.md records both.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <string>

#include "instances/generator.h"
#include "instances/loader.h"
#include "models/solution.h"
#include "solvers/neighbour_lists.h"
#include "solvers/nn/nn_solver.h"

namespace uavcover {
namespace {

std::string generated_name(int targets) { return "gen:uniform:" + std::to_string(targets) + ":1"; }

// The range of scripts/bench-scale, where a UAV serves about 1% of n: 0.32 CD at 1 000 targets,
// 0.66 CD at 10 000, 1.85 CD at 100 000.
Instance scale_instance(int targets) {
  static std::map<int, Instance> cache;
  const auto found = cache.find(targets);
  if (found != cache.end()) return found->second;
  LoadOptions options;
  options.uavs = 10;
  char range[32];
  std::snprintf(range, sizeof range, "%.4fCD", targets <= 10000 ? 0.32 * std::pow(targets / 1000.0, 0.3143) : 0.66 * std::pow(targets / 10000.0, 0.4476));
  options.range = range;
  return cache.emplace(targets, load_instance(generated_name(targets), options)).first->second;
}

void BM_Load(benchmark::State& state) {
  const auto targets = static_cast<int>(state.range(0));
  const std::string text = generated_tsplib_text(parse_generator_name(generated_name(targets)));
  LoadOptions options;
  options.uavs = 10;
  options.range = "CD";
  for (auto _ : state) {
    Instance instance = load_instance(generated_name(targets), options);
    benchmark::DoNotOptimize(instance.critical_distance());
  }
  state.counters["targets"] = targets;
  state.counters["text_bytes"] = static_cast<double>(text.size());
}
BENCHMARK(BM_Load)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);

void BM_NeighbourLists(benchmark::State& state) {
  const Instance instance = scale_instance(static_cast<int>(state.range(0)));
  std::size_t bytes = 0;
  for (auto _ : state) {
    const NeighbourLists lists(instance, kNnListLength);
    bytes = lists.bytes();
    benchmark::DoNotOptimize(bytes);
  }
  state.counters["bytes"] = static_cast<double>(bytes);
}
BENCHMARK(BM_NeighbourLists)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);

void nn_run(benchmark::State& state, bool lists) {
  const Instance instance = scale_instance(static_cast<int>(state.range(0)));
  std::size_t covered = 0;
  for (auto _ : state) {
    Solution solution;
    if (lists) {
      const NeighbourLists neighbours(instance, kNnListLength);
      solution = nearest_neighbour_routes(instance, NnRule::nearest_reachable, &neighbours);
    } else {
      solution = nearest_neighbour_routes(instance, NnRule::nearest_reachable, nullptr);
    }
    covered = 0;
    for (const Route& route : solution.routes) covered += route.targets.size();
  }
  state.counters["covered"] = static_cast<double>(covered);
}
void BM_NnWithLists(benchmark::State& state) { nn_run(state, true); }
void BM_NnFullScan(benchmark::State& state) { nn_run(state, false); }
BENCHMARK(BM_NnWithLists)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_NnFullScan)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace uavcover

BENCHMARK_MAIN();
