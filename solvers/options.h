#pragma once
// Every solver's parameters in one value, so the CLI can bind them once and the registry can make
// any solver by name.
#include "solvers/exact_dp/exact_dp_params.h"
#include "solvers/mip/mip_params.h"
#include "solvers/mmas/mmas_params.h"
#include "solvers/mmas_ls/mmas_ls_params.h"
#include "solvers/nn/nn_solver.h"

namespace uavcover {

struct SolverOptions {
  NnParams nn;
  MmasParams mmas;
  MipParams mip;
  ExactDpParams exact_dp;
  MmasLsParams mmas_ls;
};

// Each solver's parameters, as a member of SolverOptions, in the order the CLI's --help lists them.
// A new solver's parameter struct is added here once.
template <typename Visit>
void for_each_parameter_set(Visit&& visit) {
  visit(&SolverOptions::mmas);
  visit(&SolverOptions::mmas_ls);
  visit(&SolverOptions::nn);
  visit(&SolverOptions::mip);
  visit(&SolverOptions::exact_dp);
}

}  // namespace uavcover
