// Speed of mmas-ls (docs/mmas-ls.md) on a few Chao instances and ch150 (FR = CD).
//   BM_LocalSearchFromAnt/<instance>   one ant construction + full local search (the unit of work)
//   BM_RuinAndRecreate/<instance>      one iterated-local-search step from a local optimum
//   BM_Recombination/<instance>/<N>    one route-pool recombination (CBC max coverage) over the
//                                      routes of local optima, pool capped at N routes
//   BM_DefaultRun/<instance>           a whole default run, single-threaded, seed 1
// Counters: score reached, and for the default run the iterations it took.
#include <benchmark/benchmark.h>

#include <string>

#include "instances/loader.h"
#include "models/solution.h"
#include "solvers/mmas_ls/colony.h"
#include "solvers/mmas_ls/local_search.h"
#include "solvers/mmas_ls/mmas_ls_solver.h"
#include "solvers/mmas_ls/route_pool.h"
#include "solvers/mmas_ls/ruin_recreate.h"
#include "solvers/routes/plan.h"

namespace uavcover {
namespace {

Instance load(const std::string& spec) {
  LoadOptions options;
  if (spec.rfind("ch150/", 0) == 0) {
    options.uavs = std::stoi(spec.substr(6));
    options.range = "CD";
    return load_instance("ch150", options);
  }
  return load_instance(spec, options);
}

const char* const kInstances[] = {"p4.3.j", "p5.4.n", "p7.2.e", "p7.4.t", "ch150/3", "ch150/7"};

// An instance with a fresh colony (trails at tau_max) and the default local search.
struct Setup {
  explicit Setup(const std::string& spec)
      : instance(load(spec)), colony(instance, params), search(instance, params.neighbours) {
    colony.reset(1);
    colony.prepare();
  }
  Instance instance;
  MmasLsParams params;
  mmas_ls::Colony colony;
  mmas_ls::LocalSearch search;
};

// One iterated-local-search step, as a chain takes it in a run.
void ruin_recreate_and_search(const Setup& setup, routes::Plan& plan, Rng& rng) {
  mmas_ls::ruin(plan, setup.params.ruin_fraction, rng);
  mmas_ls::recreate_randomly(plan, rng);
  setup.search.run(plan);
}

void BM_LocalSearchFromAnt(benchmark::State& state, const std::string& spec) {
  Setup setup(spec);
  const mmas_ls::Colony& colony = setup.colony;
  const mmas_ls::LocalSearch& search = setup.search;
  std::uint64_t index = 0;
  double score = 0.0;
  for (auto _ : state) {
    Rng rng = Rng::derive(1, 0, index++);
    routes::Plan plan = colony.construct(rng);
    search.run(plan);
    score += static_cast<double>(plan.score());
    benchmark::DoNotOptimize(plan);
  }
  state.counters["score"] = score / static_cast<double>(state.iterations());
}

void BM_RuinAndRecreate(benchmark::State& state, const std::string& spec) {
  Setup setup(spec);
  const mmas_ls::Colony& colony = setup.colony;
  const mmas_ls::LocalSearch& search = setup.search;
  Rng start_rng(7);
  routes::Plan start = colony.construct(start_rng);
  search.run(start);
  std::uint64_t index = 0;
  double score = 0.0;
  for (auto _ : state) {
    Rng rng = Rng::derive(2, 0, index++);
    routes::Plan plan = start;
    ruin_recreate_and_search(setup, plan, rng);
    score += static_cast<double>(plan.score());
    benchmark::DoNotOptimize(plan);
  }
  state.counters["score"] = score / static_cast<double>(state.iterations());
}

void BM_Recombination(benchmark::State& state, const std::string& spec) {
  Setup setup(spec);
  const MmasLsParams& params = setup.params;
  const mmas_ls::Colony& colony = setup.colony;
  const mmas_ls::LocalSearch& search = setup.search;
  mmas_ls::RoutePool pool(static_cast<std::size_t>(state.range(0)));
  routes::Plan best(setup.instance);
  // Fill the pool as a run does: local optima of ants and of ruin-and-recreate steps from them.
  for (std::uint64_t k = 0; pool.size() < static_cast<std::size_t>(state.range(0)) * 9 / 10 && k < 20000; ++k) {
    Rng rng = Rng::derive(3, 0, k);
    routes::Plan plan = colony.construct(rng);
    search.run(plan);
    for (int step = 0; step < 4; ++step) {
      pool.add(plan);
      if (is_better(plan.objective(), best.objective())) best = plan;
      ruin_recreate_and_search(setup, plan, rng);
    }
  }
  double score = 0.0;
  for (auto _ : state) {
    mmas_ls::RoutePool copy = pool;
    const auto combined = copy.recombine(best, Deadline(), params.pool_nodes);
    score += combined ? static_cast<double>(combined->score()) : 0.0;
  }
  state.counters["pool"] = static_cast<double>(pool.size());
  state.counters["start_score"] = static_cast<double>(best.score());
  state.counters["score"] = score / static_cast<double>(state.iterations());
}

void BM_DefaultRun(benchmark::State& state, const std::string& spec) {
  const Instance instance = load(spec);
  const auto solver = make_mmas_ls_solver(MmasLsParams{});
  double score = 0.0;
  double iterations = 0.0;
  for (auto _ : state) {
    SolveContext context;
    context.seed = 1;
    const SolveResult result = solver->solve(instance, context);
    score += static_cast<double>(objective(instance, result.solution).score);
    iterations += static_cast<double>(result.stats.iterations);
  }
  state.counters["score"] = score / static_cast<double>(state.iterations());
  state.counters["iterations"] = iterations / static_cast<double>(state.iterations());
}

[[maybe_unused]] const bool kRegistered = [] {
  for (const char* spec : kInstances) {
    benchmark::RegisterBenchmark((std::string("BM_LocalSearchFromAnt/") + spec).c_str(),
                                 BM_LocalSearchFromAnt, std::string(spec))
        ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark((std::string("BM_RuinAndRecreate/") + spec).c_str(), BM_RuinAndRecreate,
                                 std::string(spec))
        ->Unit(benchmark::kMicrosecond);
  }
  for (const char* spec : {"p4.3.j", "p4.4.n", "p7.2.q"}) {
    benchmark::RegisterBenchmark((std::string("BM_Recombination/") + spec).c_str(), BM_Recombination,
                                 std::string(spec))
        ->Arg(1000)
        ->Arg(3000)
        ->Unit(benchmark::kMillisecond);
  }
  for (const char* spec : kInstances) {
    benchmark::RegisterBenchmark((std::string("BM_DefaultRun/") + spec).c_str(), BM_DefaultRun,
                                 std::string(spec))
        ->Unit(benchmark::kMillisecond)
        ->Iterations(1);
  }
  return true;
}();

}  // namespace
}  // namespace uavcover

BENCHMARK_MAIN();
