#include "solvers/mmas/mmas_solver.h"

#include <algorithm>
#include <atomic>
#include <barrier>
#include <chrono>
#include <cmath>
#include <functional>
#include <thread>
#include <utility>
#include <vector>

#include "solvers/mmas/mmas_colony.h"
#include "solvers/nn/nn_solver.h"
#include "solvers/working_memory.h"

namespace uavcover {
namespace {

// Threads that build ants together, kept alive for the whole run so that an iteration costs two
// barrier waits rather than thread start-ups. The calling thread is worker 0.
class AntWorkers {
 public:
  using Work = std::function<void(int worker)>;

  AntWorkers(int workers, Work work) : work_(std::move(work)), start_(workers), done_(workers) {
    try {
      for (int worker = 1; worker < workers; ++worker) {
        threads_.emplace_back([this, worker] { loop(worker); });
      }
    } catch (...) {
      // Release the threads already running: the missing ones leave the barrier for good.
      stop_ = true;
      const int missing = workers - 1 - static_cast<int>(threads_.size());
      for (int k = 0; k < missing; ++k) (void)start_.arrive();
      start_.arrive_and_wait();
      threads_.clear();
      throw;
    }
  }
  AntWorkers(const AntWorkers&) = delete;
  AntWorkers& operator=(const AntWorkers&) = delete;
  ~AntWorkers() {
    stop_ = true;  // published to the workers by the barrier
    if (!threads_.empty()) start_.arrive_and_wait();
    // threads_ is destroyed first (declared last), joining every worker.
  }

  // Runs `work` on every worker and returns when all have finished.
  void run() {
    if (threads_.empty()) {
      work_(0);
      return;
    }
    start_.arrive_and_wait();
    work_(0);
    done_.arrive_and_wait();
  }

 private:
  void loop(int worker) {
    while (true) {
      start_.arrive_and_wait();
      if (stop_) return;
      work_(worker);
      done_.arrive_and_wait();
    }
  }

  Work work_;
  std::barrier<> start_;
  std::barrier<> done_;
  bool stop_ = false;
  std::vector<std::jthread> threads_;
};

class MmasSolver final : public Solver {
 public:
  explicit MmasSolver(MmasParams params) : params_(params) {}
  std::string name() const override { return "mmas"; }
  nlohmann::json parameters() const override { return params_.to_json(); }
  SolveResult solve(const Instance& instance, SolveContext& context) override;

 private:
  MmasParams params_;
};

SolveResult MmasSolver::solve(const Instance& instance, SolveContext& context) {
  // Each ant keeps its routes: a node index per target and a route end per UAV.
  check_working_memory(params_.ants, working_solution_bytes(instance, sizeof(NodeIndex), sizeof(int)),
                       "--ants " + std::to_string(params_.ants));
  const auto started = std::chrono::steady_clock::now();
  SolveResult result;

  // The NN solution is the start: it fixes tau_0 and is returned if no ant beats it.
  Solution best_solution = nearest_neighbour_routes(instance);
  Objective best = objective(instance, best_solution);
  const Objective nn_objective = best;
  long long best_iteration = 0;  // 0: the NN start

  MmasColony colony(instance, params_);
  const double initial_cost = colony.cost(best.score);  // Eq. 5 (with the cost floor)
  double tau_max = 1.0 / (params_.rho * initial_cost);  // Eqs. 2-4: tau_0 = tau_max
  colony.fill_trails(tau_max);
  long long iteration = 0;
  long long updates_done = 0;  // pheromone updates (evaporation + deposits) so far
  const auto current_tau_min = [&] {  // Eq. 6, with N as --tau-min-schedule reads it
    double count = static_cast<double>(params_.iterations);
    if (params_.tau_min_schedule == MmasTauMinSchedule::current) count = static_cast<double>(iteration);
    if (params_.tau_min_schedule == MmasTauMinSchedule::updates) count = static_cast<double>(updates_done);
    return std::pow(1.0 - params_.rho, count / 10.0) * tau_max;
  };
  double tau_min = current_tau_min();

  const bool every_ant = params_.pheromone_update == MmasPheromoneUpdate::every_ant;
  // With an update after every ant the ants of an iteration depend on each other: one thread.
  const int workers = every_ant ? 1 : std::clamp(context.threads, 1, params_.ants);
  std::vector<AntSolution> ants(static_cast<std::size_t>(params_.ants));
  std::vector<AntScratch> scratch(static_cast<std::size_t>(workers), colony.make_scratch());
  std::atomic<int> next_ant{0};
  // Above the switch an iteration can take long (many targets per ant): the ants check the
  // deadline themselves, and an iteration cut short is dropped whole, so that what a run returns
  // is the result of its completed iterations (the same for every thread count).
  const bool restricted = colony.candidate_restricted();
  std::atomic<bool> iteration_cut{false};
  long long fallback_steps = 0;
  const auto build_ant = [&](int worker, int ant) {
    // Each ant draws from its own stream, so the thread that builds it does not matter.
    Rng rng = Rng::derive(context.seed, static_cast<std::uint64_t>(iteration),
                          static_cast<std::uint64_t>(ant));
    colony.construct(rng, scratch[static_cast<std::size_t>(worker)],
                     ants[static_cast<std::size_t>(ant)]);
  };
  AntWorkers pool(workers, [&](int worker) {
    for (int ant; (ant = next_ant.fetch_add(1, std::memory_order_relaxed)) < params_.ants;) {
      if (restricted && context.deadline.expired()) {
        iteration_cut.store(true, std::memory_order_relaxed);
        break;
      }
      build_ant(worker, ant);
    }
  });

  // A new best solution; under --tau-max-rule best it also raises the trail limits.
  const auto take_if_better = [&](const AntSolution& candidate) {
    if (!is_better(candidate.objective(), best)) return;
    best = candidate.objective();
    best_solution = candidate.to_solution();
    best_iteration = iteration;
    if (params_.tau_max_rule == MmasTauMaxRule::best) {
      tau_max = 1.0 / (params_.rho * colony.cost(best.score));
      tau_min = current_tau_min();
    }
  };
  // Eqs. 7-8: evaporation everywhere, then the chosen ants deposit 1/c on their edges; one call is
  // one update (the count of --tau-min-schedule updates).
  const auto update_trails = [&](const AntSolution* depositors, std::size_t count) {
    ++updates_done;
    if (params_.tau_min_schedule == MmasTauMinSchedule::updates) tau_min = current_tau_min();
    if (count == 1) {
      colony.update_trails(*depositors, 1.0 / colony.cost(depositors->score), tau_min, tau_max);
      return;
    }
    colony.evaporate_trails();
    for (std::size_t k = 0; k < count; ++k)
      colony.deposit_on_routes(depositors[k], 1.0 / colony.cost(depositors[k].score));
    colony.clamp_trails(tau_min, tau_max);
  };

  long long iterations_done = 0;
  const bool anything_to_build = !colony.construction_targets().empty();
  for (iteration = 1; anything_to_build && iteration <= params_.iterations; ++iteration) {
    if (context.deadline.expired()) {
      result.stats.interrupted = true;
      break;
    }
    tau_min = current_tau_min();
    std::size_t iteration_best = 0;  // ties go to the lowest ant index
    if (every_ant) {
      for (int ant = 0; ant < params_.ants; ++ant) {
        if (restricted && context.deadline.expired()) {  // the trails have moved: stop here
          iteration_cut.store(true, std::memory_order_relaxed);
          break;
        }
        build_ant(0, ant);
        const auto k = static_cast<std::size_t>(ant);
        if (ant == 0 || is_better(ants[k].objective(), ants[iteration_best].objective()))
          iteration_best = k;
        take_if_better(ants[iteration_best]);
        update_trails(&ants[params_.deposit == MmasDeposit::own_route ? k : iteration_best], 1);
      }
      if (iteration_cut.load(std::memory_order_relaxed)) {
        result.stats.interrupted = true;
        break;
      }
    } else {
      next_ant.store(0, std::memory_order_relaxed);
      pool.run();
      if (iteration_cut.load(std::memory_order_relaxed)) {
        result.stats.interrupted = true;
        break;
      }
      // A sequential scan in ant order: is_better's distance tolerance is not transitive, so only
      // this order gives the same pick for every thread count.
      for (std::size_t k = 1; k < ants.size(); ++k) {
        if (is_better(ants[k].objective(), ants[iteration_best].objective())) iteration_best = k;
      }
      take_if_better(ants[iteration_best]);
      switch (params_.deposit) {
        case MmasDeposit::iteration_best: update_trails(&ants[iteration_best], 1); break;
        case MmasDeposit::own_route:  // one update per ant, in ant order
          for (const AntSolution& ant : ants) update_trails(&ant, 1);
          break;
        case MmasDeposit::all_ants: update_trails(ants.data(), ants.size()); break;
      }
    }
    iterations_done = iteration;
    for (const AntSolution& ant : ants) fallback_steps += ant.fallback_steps;

    const AntSolution& winner = ants[iteration_best];
    if (context.trace != nullptr) {
      const MmasColony::TrailSpread spread = colony.trail_spread();
      context.trace->push_back(TraceRow{iteration, winner.score, winner.distance, best.score, best.distance,
                                        tau_min, tau_max, spread.min, spread.median, spread.p90, spread.max});
    }
    if (context.progress) {
      Progress progress;
      progress.iteration = iteration;
      progress.total_iterations = params_.iterations;
      progress.best_score = best.score;
      progress.best_distance = best.distance;
      context.progress(progress);
    }
  }

  result.solution = without_empty_routes(std::move(best_solution));
  result.stats.iterations = iterations_done;
  result.stats.details = {
      {"nn_score", nn_objective.score},
      {"nn_distance", nn_objective.distance},
      {"initial_cost", initial_cost},
      {"tau_max", tau_max},
      {"tau_min", tau_min},
      {"best_iteration", best_iteration},
      {"pheromone_updates", updates_done},
      {"ant_constructions", iterations_done * params_.ants},
      {"construction_targets", colony.construction_targets().size()},
      {"threads", workers},
  };
  if (restricted) {  // only above the switch, so the paper's runs report what they always did
    result.stats.details["candidate_arcs"] = colony.trail_arcs();
    result.stats.details["fallback_steps"] = fallback_steps;
  }
  result.stats.time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return result;
}

}  // namespace

std::unique_ptr<Solver> make_mmas_solver(const MmasParams& params) {
  params.validate();
  return std::make_unique<MmasSolver>(params);
}

}  // namespace uavcover
