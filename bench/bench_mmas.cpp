// Speed of the paper's MMAS on its own instance: ch150 with 5 UAVs at FR = CD.
//   BM_AntConstruction          ants per second with the precomputed tau^alpha * eta^beta table
//   BM_AntConstructionNaivePow  the same ants with pow() per candidate: the baseline for the table
//   BM_TrailUpdate              one evaporation + deposit + weight refresh (once per iteration)
//   BM_PaperRun/threads:N       one full run, Table 2 (151 ants x 1000 iterations)
// docs/performance.md records the figures.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "instances/loader.h"
#include "models/solution.h"
#include "solvers/mmas/mmas_colony.h"
#include "solvers/mmas/mmas_solver.h"
#include "solvers/nn/nn_solver.h"

namespace uavcover {
namespace {

const Instance& paper_instance() {
  static const Instance instance = [] {
    LoadOptions options;
    options.uavs = 5;
    options.range = "CD";
    return load_instance("ch150", options);
  }();
  return instance;
}

// A colony in the state of the paper's first iteration: every trail at tau_0 = 1 / (rho c_init).
MmasColony initial_colony(const Instance& instance, const MmasParams& params) {
  MmasColony colony(instance, params);
  const Objective nn = objective(instance, nearest_neighbour_routes(instance));
  colony.fill_trails(1.0 / (params.rho * colony.cost(nn.score)));
  return colony;
}

void BM_AntConstruction(benchmark::State& state) {
  const Instance& instance = paper_instance();
  const MmasParams params;
  const MmasColony colony = initial_colony(instance, params);
  AntScratch scratch = colony.make_scratch();
  AntSolution ant;
  std::uint64_t index = 0;
  double covered = 0.0;
  for (auto _ : state) {
    Rng rng = Rng::derive(1, 0, index++);
    colony.construct(rng, scratch, ant);
    covered += static_cast<double>(ant.targets.size());
    benchmark::DoNotOptimize(ant.distance);
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["targets_per_ant"] = covered / static_cast<double>(state.iterations());
}
BENCHMARK(BM_AntConstruction);

// The textbook way: p_ij from pow(tau, alpha) * pow(1/d, beta) computed for every candidate at
// every step, candidates found by scanning all targets with a visited flag.
void BM_AntConstructionNaivePow(benchmark::State& state) {
  const Instance& instance = paper_instance();
  const MmasParams params;
  const MmasColony colony = initial_colony(instance, params);
  const NodeIndex end = instance.end_depot();
  std::vector<char> visited(static_cast<std::size_t>(instance.num_nodes()));
  std::vector<NodeIndex> candidates;
  std::vector<double> weights;
  std::uint64_t index = 0;
  double covered = 0.0;
  for (auto _ : state) {
    Rng rng = Rng::derive(1, 0, index++);
    std::fill(visited.begin(), visited.end(), 0);
    int ant_targets = 0;
    for (int uav = 0; uav < instance.uavs(); ++uav) {
      NodeIndex current = Instance::start_depot();
      Distance flown = 0.0;
      int route_targets = 0;
      while (true) {
        candidates.clear();
        weights.clear();
        double total = 0.0;
        for (NodeIndex j = instance.first_target(); j <= instance.last_target(); ++j) {
          if (visited[static_cast<std::size_t>(j)]) continue;
          const Distance step = instance.distance(current, j);
          if (!fits_range(flown + step + instance.distance(j, end), instance.flight_range()))
            continue;
          const double weight = std::pow(colony.trail(current, j), params.alpha) *
                                std::pow(1.0 / std::max(step, 1e-9), params.beta);
          candidates.push_back(j);
          weights.push_back(weight);
          total += weight;
        }
        if (candidates.empty()) break;
        double draw = rng.uniform() * total;
        std::size_t chosen = 0;
        while (chosen + 1 < candidates.size() && draw >= weights[chosen]) draw -= weights[chosen++];
        const NodeIndex next = candidates[chosen];
        visited[static_cast<std::size_t>(next)] = 1;
        flown += instance.distance(current, next);
        current = next;
        ++route_targets;
      }
      if (route_targets == 0) break;
      ant_targets += route_targets;
    }
    covered += ant_targets;
    benchmark::DoNotOptimize(ant_targets);
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["targets_per_ant"] = covered / static_cast<double>(state.iterations());
}
BENCHMARK(BM_AntConstructionNaivePow);

void BM_TrailUpdate(benchmark::State& state) {
  const Instance& instance = paper_instance();
  const MmasParams params;
  MmasColony colony = initial_colony(instance, params);
  AntScratch scratch = colony.make_scratch();
  AntSolution ant;
  Rng rng(1);
  colony.construct(rng, scratch, ant);
  const double tau_max = colony.max_trail();
  for (auto _ : state) {
    colony.update_trails(ant, 1.0 / colony.cost(ant.score), 0.3 * tau_max, tau_max);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_TrailUpdate);

void BM_PaperRun(benchmark::State& state) {
  const Instance& instance = paper_instance();
  const MmasParams params;  // Table 2
  const auto solver = make_mmas_solver(params);
  Objective found;
  for (auto _ : state) {
    SolveContext context;
    context.seed = 1;
    context.threads = static_cast<int>(state.range(0));
    const SolveResult result = solver->solve(instance, context);
    found = objective(instance, result.solution);
  }
  const Objective nn = objective(instance, nearest_neighbour_routes(instance));
  state.counters["score"] = static_cast<double>(found.score);
  state.counters["distance"] = found.distance;
  state.counters["nn_score"] = static_cast<double>(nn.score);
}
BENCHMARK(BM_PaperRun)
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3)
    ->UseRealTime();

}  // namespace
}  // namespace uavcover

BENCHMARK_MAIN();
