#pragma once
// 2-opt and Or-opt on one route, swept to a local optimum: the intra-route part of the local
// search's shortening, and the re-sequencing InsertAndShorten evaluates its moves with.
#include "solvers/deadline.h"
#include "solvers/mmas_ls/operators/or_opt.h"
#include "solvers/mmas_ls/operators/two_opt.h"

namespace uavcover::mmas_ls {

class RouteShortening {
 public:
  // With a `deadline` (may be null) every sweep returns between two moves once it has expired (the
  // plan stays feasible; a sweep on a route of a thousand targets runs for seconds).
  RouteShortening(bool symmetric, const Deadline* deadline) : two_opt_(symmetric), or_opt_(symmetric), deadline_(deadline) {}

  // First-improvement 2-opt on route r until no reversal shortens it; true when it changed the route.
  bool two_opt(Plan& plan, int r) const;
  // First-improvement Or-opt (segments of 1..3, both orientations) on route r, likewise.
  bool or_opt(Plan& plan, int r) const;
  // Both in turn until neither changes route r.
  bool shorten(Plan& plan, int r) const;

 private:
  bool out_of_time() const { return deadline_ != nullptr && deadline_->expired(); }
  TwoOpt two_opt_;
  OrOpt or_opt_;
  const Deadline* deadline_;
};

}  // namespace uavcover::mmas_ls
