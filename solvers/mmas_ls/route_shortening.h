#pragma once
// 2-opt and Or-opt on one route, swept to a local optimum: the intra-route part of the local
// search's shortening, and the re-sequencing InsertAndShorten evaluates its moves with.
#include <vector>

#include "solvers/deadline.h"
#include "solvers/mmas_ls/operators/or_opt.h"
#include "solvers/mmas_ls/operators/two_opt.h"

namespace uavcover::mmas_ls {

class RouteShortening {
 public:
  // With a `deadline` (may be null) every sweep returns between two moves once it has expired (the
  // plan stays feasible; a sweep on a route of a thousand targets runs for seconds).
  // With `near` (each node's nearest targets; may be null, only used on symmetric distances) the
  // sweeps are granular: 2-opt tries only the reversals that make a node adjacent to one of its
  // nearest targets, Or-opt only the gaps next to the segment ends' nearest targets. Large
  // instances (large_instance.h): a full sweep of a route of 1 000 targets is 10^6 moves.
  RouteShortening(bool symmetric, const Deadline* deadline, const std::vector<std::vector<NodeIndex>>* near = nullptr)
      : symmetric_(symmetric), two_opt_(symmetric), or_opt_(symmetric), deadline_(deadline),
        near_(symmetric ? near : nullptr) {}

  // First-improvement 2-opt on route r until no reversal shortens it; true when it changed the route.
  bool two_opt(Plan& plan, int r) const;
  // First-improvement Or-opt (segments of 1..3, both orientations) on route r, likewise.
  bool or_opt(Plan& plan, int r) const;
  // Both in turn until neither changes route r; then marks the route shortened (certified).
  bool shorten(Plan& plan, int r) const;

 private:
  bool out_of_time() const { return deadline_ != nullptr && deadline_->expired(); }
  // shorten() certifies routes (Plan::mark_shortened) and the full sweeps skip the moves a
  // certificate has turned down: symmetric distances, no granular lists.
  bool certifies() const { return symmetric_ && near_ == nullptr; }
  bool two_opt_near(Plan& plan, int r) const;
  bool symmetric_;
  TwoOpt two_opt_;
  OrOpt or_opt_;
  const Deadline* deadline_;
  const std::vector<std::vector<NodeIndex>>* near_;
};

}  // namespace uavcover::mmas_ls
