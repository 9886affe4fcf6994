#pragma once
// The ruin and recreate steps of the iterated local search chains (docs/mmas-ls.md).
#include "models/random.h"
#include "solvers/mmas_ls/unrouted_screen.h"
#include "solvers/routes/plan.h"

namespace uavcover::mmas_ls {

using routes::Plan;

// Removes targets from the plan to leave a local optimum: either the targets nearest to a random
// served one (a spatial ruin of up to `max_fraction` of the served targets) or one whole route.
void ruin(Plan& plan, double max_fraction, Rng& rng);
// Puts unrouted targets back in random order, each at its cheapest feasible gap (randomised so that
// the local search after a ruin does not just rebuild the same routes).
void recreate_randomly(Plan& plan, Rng& rng);
// The same over the unrouted targets `screen` lets through, each on the routes it is tried on
// (LocalSearch::screen: all of them below the large-instance size).
void recreate_randomly(Plan& plan, Rng& rng, UnroutedScreen& screen);

}  // namespace uavcover::mmas_ls
