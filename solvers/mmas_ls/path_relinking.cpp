#include "solvers/mmas_ls/path_relinking.h"

#include <algorithm>
#include <utility>

namespace uavcover::mmas_ls {

namespace {

using Leg = std::pair<NodeIndex, NodeIndex>;

std::vector<Leg> legs(const Plan& plan) {
  std::vector<Leg> out;
  const NodeIndex end = Instance::start_depot();  // both depots count as one node
  for (int r = 0; r < plan.num_routes(); ++r) {
    const auto& route = plan.route(r);
    if (route.empty()) continue;
    NodeIndex previous = Instance::start_depot();
    for (NodeIndex t : route) {
      out.emplace_back(std::min(previous, t), std::max(previous, t));
      previous = t;
    }
    out.emplace_back(std::min(previous, end), std::max(previous, end));
  }
  std::sort(out.begin(), out.end());
  return out;
}

// Does some route of `plan` visit exactly these targets (in any order)?
bool flies(const Plan& plan, const std::vector<NodeIndex>& target_set) {
  if (target_set.empty()) return true;
  const int r = plan.route_of(target_set.front());
  if (r < 0 || plan.route_size(r) != static_cast<int>(target_set.size())) return false;
  for (NodeIndex t : target_set) {
    if (plan.route_of(t) != r) return false;
  }
  return true;
}

// Puts `route` (in its order) into the plan: its targets leave their routes, it replaces the
// route sharing most of them among the free slots (the lowest index among equals; an empty slot
// when none shares any), and the targets it displaces become unrouted. False when a shortened
// route no longer fits (possible only without the triangle inequality) or no slot is free.
bool impose(Plan& plan, const std::vector<NodeIndex>& route, std::vector<char>& fixed) {
  std::vector<int> shared(static_cast<std::size_t>(plan.num_routes()), 0);
  for (NodeIndex t : route) {
    const int r = plan.route_of(t);
    if (r >= 0) ++shared[static_cast<std::size_t>(r)];
  }
  int slot = -1;
  for (int r = 0; r < plan.num_routes(); ++r) {
    if (fixed[static_cast<std::size_t>(r)] != 0) continue;
    if (slot < 0) {
      slot = r;
      continue;
    }
    const auto sr = shared[static_cast<std::size_t>(r)];
    const auto ss = shared[static_cast<std::size_t>(slot)];
    if (sr > ss || (sr == ss && ss == 0 && plan.route_size(r) < plan.route_size(slot))) slot = r;
  }
  if (slot < 0) return false;
  for (NodeIndex t : route) {
    const int r = plan.route_of(t);
    if (r >= 0 && r != slot) plan.erase(r, plan.position_of(t));
  }
  plan.clear_route(slot);
  plan.assign(slot, route);
  fixed[static_cast<std::size_t>(slot)] = 1;
  for (int r = 0; r < plan.num_routes(); ++r) {
    if (!plan.fits(plan.length(r))) return false;
  }
  return true;
}

}  // namespace

double plan_distance(const Plan& a, const Plan& b) {
  const std::vector<Leg> la = legs(a);
  const std::vector<Leg> lb = legs(b);
  if (la.empty() && lb.empty()) return 0.0;
  std::size_t common = 0;
  std::size_t i = 0;
  std::size_t j = 0;
  while (i < la.size() && j < lb.size()) {
    if (la[i] < lb[j]) {
      ++i;
    } else if (lb[j] < la[i]) {
      ++j;
    } else {
      ++common;
      ++i;
      ++j;
    }
  }
  const std::size_t total = la.size() + lb.size();
  return static_cast<double>(total - 2 * common) / static_cast<double>(total);
}

EliteSet::EliteSet(std::size_t capacity, double min_distance)
    : capacity_(std::max<std::size_t>(capacity, 1)), min_distance_(min_distance) {}

bool EliteSet::offer(const Plan& candidate) {
  // Not better than the worst of a full set: better than no member, so it cannot enter.
  if (plans_.size() >= capacity_ && !is_better(candidate.objective(), plans_.back().objective())) return false;
  std::size_t closest = plans_.size();
  double closest_distance = 2.0;
  for (std::size_t k = 0; k < plans_.size(); ++k) {
    const double gap = plan_distance(candidate, plans_[k]);
    if (gap < closest_distance) {
      closest_distance = gap;
      closest = k;
    }
  }
  std::size_t slot = plans_.size();
  if (closest < plans_.size() && closest_distance < min_distance_) {
    if (!is_better(candidate.objective(), plans_[closest].objective())) return false;
    slot = closest;
  } else if (plans_.size() >= capacity_) {
    slot = plans_.size() - 1;  // better than the worst: checked on entry
  }
  if (slot == plans_.size()) {
    plans_.push_back(candidate);
  } else {
    plans_[slot] = candidate;
  }
  // Best first (stable: among equals the member held longer stays ahead).
  std::stable_sort(plans_.begin(), plans_.end(),
                   [](const Plan& x, const Plan& y) { return is_better(x.objective(), y.objective()); });
  return true;
}

std::optional<Plan> relink(const Plan& from, const Plan& guide, const LocalSearch& search) {
  std::vector<std::vector<NodeIndex>> missing;  // the guide's routes `from` does not fly, in flight order
  for (int r = 0; r < guide.num_routes(); ++r) {
    if (guide.route_size(r) > 0 && !flies(from, guide.route(r))) missing.push_back(guide.route(r));
  }
  if (missing.size() < 2) return std::nullopt;
  Plan current = from;
  std::vector<char> fixed(static_cast<std::size_t>(current.num_routes()), 0);
  std::optional<Plan> best;
  // The last imposition would leave the guide (or a repair of it): stop one step short.
  while (missing.size() >= 2) {
    std::optional<Plan> step;
    std::vector<char> step_fixed;
    std::size_t step_index = 0;
    for (std::size_t k = 0; k < missing.size(); ++k) {
      Plan trial = current;
      std::vector<char> trial_fixed = fixed;
      if (!impose(trial, missing[k], trial_fixed)) continue;
      search.improve(trial, Neighbourhood::insert);
      if (!step || is_better(trial.objective(), step->objective())) {
        step = std::move(trial);
        step_fixed = std::move(trial_fixed);
        step_index = k;
      }
    }
    if (!step) break;
    current = std::move(*step);
    fixed = std::move(step_fixed);
    missing.erase(missing.begin() + static_cast<std::ptrdiff_t>(step_index));
    Plan polished = current;
    search.run(polished);
    if (!best || is_better(polished.objective(), best->objective())) best = std::move(polished);
  }
  return best;
}

}  // namespace uavcover::mmas_ls
