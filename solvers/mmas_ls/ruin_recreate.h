#pragma once
// The ruin and recreate steps of the iterated local search chains (docs/mmas-ls.md).
#include <limits>

#include "models/random.h"
#include "solvers/deadline.h"
#include "solvers/mmas_ls/unrouted_screen.h"
#include "solvers/routes/plan.h"

namespace uavcover::mmas_ls {

using routes::Plan;

// Removes targets from the plan to leave a local optimum: either the targets nearest to a random
// served one (a spatial ruin of up to `max_fraction` of the served targets) or one whole route.
// Never more than `max_targets` (a longer route is cut as a string instead of cleared); with one
// route, never the whole route (a string of it instead).
void ruin(Plan& plan, double max_fraction, Rng& rng, int max_targets = std::numeric_limits<int>::max());
// Puts unrouted targets back in random order, each at its cheapest feasible gap (randomised so that
// the local search after a ruin does not just rebuild the same routes).
void recreate_randomly(Plan& plan, Rng& rng);
// The same over the unrouted targets `screen` lets through, each on the routes it is tried on
// (LocalSearch::screen: all of them below the large-instance size). Stops between two insertions
// once `deadline` (may be null) has expired: on 100 000 targets a recreate takes seconds.
void recreate_randomly(Plan& plan, Rng& rng, UnroutedScreen& screen, const Deadline* deadline = nullptr);

}  // namespace uavcover::mmas_ls
