#include "solvers/routes/cbc_run.h"

#include <algorithm>
#include <cmath>

namespace uavcover {

namespace {

Deadline earlier(const Deadline& deadline, double by_s) {
  if (!(by_s > 0.0) || !deadline.has_limit()) return deadline;
  // Never 0: a Deadline of 0 seconds has no limit.
  return Deadline(std::max(1e-9, deadline.remaining_s() - by_s), deadline.stop_flag());
}

}  // namespace

CbcRun::CbcRun(const OsiClpSolverInterface& lp, const Deadline& deadline, const CbcSettings& settings)
    : deadline_(deadline), search_deadline_(earlier(deadline, settings.wind_down_s)), model_(lp) {
  const int log_level = settings.log ? 1 : 0;
  model_.setLogLevel(log_level);
  model_.messageHandler()->setLogLevel(log_level);
  model_.solver()->messageHandler()->setLogLevel(log_level);
  // 0 threads: CBC's serial code, whose search does not depend on the machine.
  model_.setNumberThreads(0);
  if (settings.cutoff_increment > 0.0) model_.setCutoffIncrement(settings.cutoff_increment);
  if (std::isfinite(settings.cutoff)) model_.setCutoff(settings.cutoff);
  if (settings.max_nodes >= 0) model_.setMaximumNodes(settings.max_nodes);
  if (settings.number_strong >= 0) model_.setNumberStrong(settings.number_strong);
  if (settings.number_before_trust >= 0) model_.setNumberBeforeTrust(settings.number_before_trust);
  limit_cbc_time(model_, search_deadline_);
  // The handler is cloned by CBC: the local one may go.
  CbcDeadlineHandler handler(&search_deadline_, settings.report);
  model_.passInEventHandler(&handler);
}

void CbcRun::set_start(const std::vector<double>& values, double objective) {
  model_.setBestSolution(values.data(), static_cast<int>(values.size()), objective, true);
}

bool CbcRun::solve_root() {
  if (auto* clp = dynamic_cast<OsiClpSolverInterface*>(model_.solver())) {
    solve_lp_within(*clp, deadline_, [this] { model_.initialSolve(); });
  } else {
    model_.initialSolve();
  }
  return model_.solver()->isProvenOptimal() && !deadline_.expired();
}

void CbcRun::branch_and_bound() {
  const TreeLpWatch watch(model_, deadline_);
  model_.branchAndBound();
  tree_lp_cut_ = watch.fired();
}

bool CbcRun::stopped() const {
  return deadline_.expired() || model_.isSecondsLimitReached() || model_.status() != 0;
}

}  // namespace uavcover
