#pragma once
// Picks a solver by name.
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "solvers/mip/mip_solver.h"
#include "solvers/options.h"
#include "solvers/solver.h"

namespace uavcover {

struct SolverEntry {
  std::string name;
  std::string description;
  std::function<std::unique_ptr<Solver>(const SolverOptions&)> make;
  bool exact = false;  // proves optimality and bounds beyond the trivial one (reports list them)
};

const std::vector<SolverEntry>& solver_registry();
std::vector<std::string> solver_names();
// Whether `name` is a registered exact method (mip, exact-dp); false for heuristics and unknown names.
bool is_exact_solver(std::string_view name);
// Throws std::invalid_argument naming the known solvers when `name` is not one of them, or when the
// solver's parameters are out of range.
std::unique_ptr<Solver> make_solver(std::string_view name, const SolverOptions& options);

// The MIP's warm-start heuristic as `params.warm_start_solver` names it, made by this registry with
// default options (MMAS with `warm_start_iterations` iterations): none for "nn", nor for MMAS
// with no iterations.
WarmStartHeuristic mip_warm_start(const MipParams& params);

}  // namespace uavcover
