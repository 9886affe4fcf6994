#pragma once
// The local-search driver: it owns the neighbourhood loops (which moves each operator is asked to
// evaluate, in what order, and which improving one is applied) and the per-route version stamps
// that let it skip routes and route pairs already at a local optimum. The operators
// (operators/*.h) only evaluate and apply single moves.
//
// run(): shorten routes (intra- then inter-route moves) until no move shortens, then raise the
// score (Insert, EjectionInsert, Replace, DropAndFill, InsertAndShorten); repeat while anything
// improves.
#include <array>
#include <utility>
#include <vector>

#include "solvers/deadline.h"
#include "solvers/mmas_ls/neighbours.h"
#include "solvers/mmas_ls/operators/drop_and_fill.h"
#include "solvers/mmas_ls/operators/ejection_insert.h"
#include "solvers/mmas_ls/operators/exchange.h"
#include "solvers/mmas_ls/operators/insert.h"
#include "solvers/mmas_ls/operators/insert_and_shorten.h"
#include "solvers/mmas_ls/operators/relocate.h"
#include "solvers/mmas_ls/operators/replace.h"
#include "solvers/mmas_ls/operators/two_opt_star.h"
#include "solvers/mmas_ls/route_shortening.h"
#include "solvers/mmas_ls/unrouted_screen.h"
#include "solvers/routes/plan.h"

namespace uavcover::mmas_ls {

// The neighbourhood sweeps the driver runs, shortening ones first.
enum class Neighbourhood {
  two_opt,
  or_opt,
  relocate,
  exchange,
  two_opt_star,
  insert,
  replace,
  ejection_insert,
  drop_and_fill,
  insert_and_shorten,
};
inline constexpr std::array<Neighbourhood, 10> kNeighbourhoods = {
    Neighbourhood::two_opt,         Neighbourhood::or_opt,        Neighbourhood::relocate,
    Neighbourhood::exchange,        Neighbourhood::two_opt_star,  Neighbourhood::insert,
    Neighbourhood::replace,         Neighbourhood::ejection_insert, Neighbourhood::drop_and_fill,
    Neighbourhood::insert_and_shorten};
// The operator's name ("2-opt", "relocate", ...).
const char* name(Neighbourhood neighbourhood);

class LocalSearch {
 public:
  // `neighbours`: how many nearest targets the inter-route moves look at. With a `deadline` (may be
  // null) every run stops between two moves once it has expired.
  LocalSearch(const Instance& instance, int neighbours, const Deadline* deadline = nullptr);

  // Runs every neighbourhood to a common local optimum (or until the deadline). Never lowers the
  // plan's objective.
  void run(Plan& plan) const;
  // Only the shortening neighbourhoods: same targets, shorter routes.
  bool shorten(Plan& plan) const;
  // One neighbourhood alone, swept until it finds no improving move; true when it changed the plan.
  bool improve(Plan& plan, Neighbourhood neighbourhood) const;
  // The unrouted targets the score sweeps try on each route of `plan`: all of them below the
  // large-instance size, those near the route above it (unrouted_screen.h).
  UnroutedScreen screen(const Plan& plan) const;

 private:
  // What shorten() knows about the route versions of one plan (see shorten's comments).
  struct ShortenMemo {
    std::vector<unsigned long long> intra_done;
    std::vector<std::pair<unsigned long long, unsigned long long>> pair_idle;
  };
  bool shorten(Plan& plan, ShortenMemo& memo) const;
  bool out_of_time() const { return deadline_ != nullptr && deadline_->expired(); }
  // The sweeps (local_search.cpp: shortening; score_sweeps.cpp: raising the score).
  bool relocate_sweep(Plan& plan) const;
  bool exchange_sweep(Plan& plan) const;
  bool two_opt_star_sweep(Plan& plan) const;
  bool two_opt_star_pair(Plan& plan, int ra, int rb) const;
  bool two_opt_star_near(Plan& plan, int ra, int rb) const;  // large instances
  bool insert_sweep(Plan& plan) const;
  bool replace_sweep(Plan& plan) const;
  bool ejection_insert_sweep(Plan& plan) const;
  bool drop_and_fill_sweep(Plan& plan) const;
  bool insert_and_shorten_sweep(Plan& plan) const;

  NearestTargetLists neighbours_;
  bool screen_unrouted_;  // large instance (large_instance.h): screen the unrouted targets
  const Deadline* deadline_;
  RouteShortening route_shortening_;
  Relocate relocate_;
  Exchange exchange_;
  TwoOptStar two_opt_star_;
  Insert insert_;
  Replace replace_;
  EjectionInsert ejection_insert_;
  InsertAndShorten insert_and_shorten_;
  DropAndFill drop_and_fill_;
};

}  // namespace uavcover::mmas_ls
