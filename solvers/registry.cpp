#include "solvers/registry.h"

#include <stdexcept>

#include "solvers/exact_dp/exact_dp_solver.h"
#include "solvers/mip/mip_solver.h"
#include "solvers/mmas/mmas_solver.h"
#include "solvers/mmas_ls/mmas_ls_solver.h"
#include "solvers/nn/nn_solver.h"
#include "solvers/reachability.h"

namespace uavcover {

namespace {

// More UAVs than targets any route could visit never help, and every solver's memory grows with
// the fleet (mmas-ls's pair tables as m²): each solver sees the fleet capped at that count. The
// solution stays valid for the real fleet (the extra UAVs stay at the base).
class FleetCappedSolver final : public Solver {
 public:
  explicit FleetCappedSolver(std::unique_ptr<Solver> inner) : inner_(std::move(inner)) {}
  std::string name() const override { return inner_->name(); }
  nlohmann::json parameters() const override { return inner_->parameters(); }
  SolveResult solve(const Instance& instance, SolveContext& context) override {
    const int fleet = useful_fleet(instance);
    if (fleet >= instance.uavs()) return inner_->solve(instance, context);
    SolveResult result = inner_->solve(instance.with_fleet(fleet, instance.flight_range()), context);
    result.stats.fleet_capped_from = instance.uavs();
    result.stats.fleet_capped_to = fleet;
    return result;
  }

 private:
  std::unique_ptr<Solver> inner_;
};

}  // namespace

WarmStartHeuristic mip_warm_start(const MipParams& params) {
  const std::string& name = params.warm_start_solver;
  const bool wanted = name == "mmas-ls" || (name == "mmas" && params.warm_start_iterations > 0);
  if (!wanted) return {};
  SolverOptions options;
  options.mmas.iterations = params.warm_start_iterations;
  return {name, [name, options](const Instance& instance, SolveContext& context) {
            return make_solver(name, options)->solve(instance, context).solution;
          }};
}

const std::vector<SolverEntry>& solver_registry() {
  // Heuristics first, from the paper's baseline to our strongest, then the exact methods.
  static const std::vector<SolverEntry> registry = {
      {"nn", "the paper's nearest-neighbour heuristic (deterministic)",
       [](const SolverOptions& o) { return make_nn_solver(o.nn); }},
      {"mmas", "the paper's Max-Min Ant System (Karakaya 2014, Sec. 4)",
       [](const SolverOptions& o) { return make_mmas_solver(o.mmas); }},
      {"mmas-ls", "MAX-MIN Ant System with local search and ruin-and-recreate (strongest TOP heuristic)",
       [](const SolverOptions& o) { return make_mmas_ls_solver(o.mmas_ls); }},
      {"mip", "exact TOP MIP on CBC: distance-flow model, connectivity and clique cuts",
       [](const SolverOptions& o) { return make_mip_solver(o.mip, mip_warm_start(o.mip)); }, true},
      {"exact-dp", "exact subset DP for tiny instances (Held-Karp + packing)",
       [](const SolverOptions& o) { return make_exact_dp_solver(o.exact_dp); }, true},
  };
  return registry;
}

std::vector<std::string> solver_names() {
  std::vector<std::string> names;
  for (const auto& entry : solver_registry()) names.push_back(entry.name);
  return names;
}

namespace {

// The registry's entry called `name`, or null.
const SolverEntry* find_solver_entry(std::string_view name) {
  for (const auto& entry : solver_registry()) {
    if (entry.name == name) return &entry;
  }
  return nullptr;
}

}  // namespace

bool is_exact_solver(std::string_view name) {
  const SolverEntry* entry = find_solver_entry(name);
  return entry != nullptr && entry->exact;
}

std::unique_ptr<Solver> make_solver(std::string_view name, const SolverOptions& options) {
  if (const SolverEntry* entry = find_solver_entry(name)) {
    return std::make_unique<FleetCappedSolver>(entry->make(options));
  }
  std::string known;
  for (const auto& entry : solver_registry()) known += (known.empty() ? "" : ", ") + entry.name;
  throw std::invalid_argument("unknown solver '" + std::string(name) + "' (known: " + known + ")");
}

}  // namespace uavcover
