#include "solvers/mmas_ls/colony.h"

#include <algorithm>
#include <cmath>

#include <cstdio>
#include <stdexcept>

#include "solvers/mmas_ls/large_instance.h"
#include "solvers/working_memory.h"

namespace uavcover::mmas_ls {

namespace {
constexpr double kMinimumArcLength = 1e-6;  // coincident points: eta stays finite
// On large instances a node's candidates are the best by eta among this many times as many of its
// nearest targets (the k-d tree's lists): all of them with unit scores, where eta is 1 / d.
constexpr int kCandidateSearchFactor = 2;
}  // namespace

double Colony::table_bytes(const Instance& instance, const MmasLsParams& params) {
  const double nodes = instance.num_nodes();
  if (!is_large_instance(instance)) return 3.0 * 8.0 * nodes * nodes + 4.0 * nodes * params.candidates;
  // Three doubles and an index per candidate slot, and the k-d tree's lists while building.
  return nodes * params.candidates * (3.0 * 8.0 + 4.0) + nodes * kCandidateSearchFactor * params.candidates * 4.0;
}

void check_colony_memory(const Instance& instance, const MmasLsParams& params) {
  const double needed = Colony::table_bytes(instance, params);
  if (needed <= kWorkingMemoryLimitBytes) return;
  char text[256];
  std::snprintf(text, sizeof text,
                "mmas-ls: the pheromone tables of %d nodes (n x n, no coordinates to restrict them to candidate "
                "arcs) need about %.1f GiB, above the 4 GiB limit of a solver's working memory; use --subsample",
                instance.num_nodes(), needed / double(1ull << 30));
  throw std::invalid_argument(text);
}

double Colony::eta_power(NodeIndex from, NodeIndex to) const {
  const double eta = std::pow(static_cast<double>(instance_->score(to)), params_.score_exponent) /
                     std::max(instance_->distance(from, to), kMinimumArcLength);
  return std::pow(eta, params_.beta);
}

Colony::Colony(const Instance& instance, const MmasLsParams& params, const Deadline* deadline)
    : instance_(&instance),
      params_(params),
      deadline_(deadline),
      nodes_(instance.num_nodes()),
      sparse_(is_large_instance(instance)) {
  score_bound_ = 0.0;
  for (NodeIndex t : instance.reachable_targets()) score_bound_ += static_cast<double>(instance.score(t));
  if (score_bound_ <= 0.0) score_bound_ = 1.0;
  if (sparse_) {
    build_candidate_tables(deadline);
    return;
  }
  const auto arcs = static_cast<std::size_t>(nodes_) * static_cast<std::size_t>(nodes_);
  eta_power_.assign(arcs, 0.0);
  tau_.assign(arcs, 1.0);
  weight_.assign(arcs, 0.0);
  candidates_.resize(static_cast<std::size_t>(nodes_));
  const auto reachable = instance.reachable_targets();
  for (NodeIndex i = 0; i < nodes_; ++i) {
    if (deadline != nullptr && deadline->expired()) return;  // unusable, and the caller stops
    for (NodeIndex j : reachable) {
      if (i == j) continue;
      const double eta = std::pow(static_cast<double>(instance.score(j)), params.score_exponent) /
                         std::max(instance.distance(i, j), kMinimumArcLength);
      eta_power_[index(i, j)] = std::pow(eta, params.beta);
    }
    std::vector<NodeIndex> list;
    for (NodeIndex j : reachable) {
      if (j != i && instance.score(j) > 0) list.push_back(j);
    }
    const auto keep = std::min<std::size_t>(static_cast<std::size_t>(params.candidates), list.size());
    std::partial_sort(list.begin(), list.begin() + static_cast<std::ptrdiff_t>(keep), list.end(),
                      [&](NodeIndex a, NodeIndex b) {
                        const double ea = eta_power_[index(i, a)];
                        const double eb = eta_power_[index(i, b)];
                        return ea != eb ? ea > eb : a < b;
                      });
    list.resize(keep);
    candidates_[static_cast<std::size_t>(i)] = std::move(list);
  }
}

void Colony::build_candidate_tables(const Deadline* deadline) {
  // The tables and the k-d tree lists take seconds on 100 000 targets on a loaded machine: not when
  // the run is over already.
  if (deadline != nullptr && deadline->expired()) return;
  const Instance& instance = *instance_;
  const auto stride = static_cast<std::size_t>(params_.candidates);
  const auto slots = static_cast<std::size_t>(nodes_) * stride;
  eta_power_.assign(slots, 0.0);
  tau_.assign(slots, 1.0);
  weight_.assign(slots, 0.0);
  candidates_.resize(static_cast<std::size_t>(nodes_));
  std::vector<char> reachable(static_cast<std::size_t>(nodes_), 0);
  for (NodeIndex t : instance.reachable_targets()) reachable[static_cast<std::size_t>(t)] = 1;
  const uavcover::NeighbourLists nearest(instance, kCandidateSearchFactor * params_.candidates);
  std::vector<std::pair<double, NodeIndex>> ranked;
  for (NodeIndex i = 0; i < nodes_; ++i) {
    if (i % 1024 == 0 && deadline != nullptr && deadline->expired()) return;  // unusable, as above
    ranked.clear();
    for (NodeIndex j : nearest.of(i)) {
      if (reachable[static_cast<std::size_t>(j)] && instance.score(j) > 0) ranked.emplace_back(-eta_power(i, j), j);
    }
    std::sort(ranked.begin(), ranked.end());  // highest eta first, ties by index
    if (ranked.size() > stride) ranked.resize(stride);
    auto& list = candidates_[static_cast<std::size_t>(i)];
    for (std::size_t s = 0; s < ranked.size(); ++s) {
      list.push_back(ranked[s].second);
      eta_power_[static_cast<std::size_t>(i) * stride + s] = -ranked[s].first;
    }
  }
}

std::size_t Colony::slot(NodeIndex from, NodeIndex to) const {
  if (!sparse_) return index(from, to);
  const auto& list = candidates_[static_cast<std::size_t>(from)];
  for (std::size_t s = 0; s < list.size(); ++s) {
    if (list[s] == to) return static_cast<std::size_t>(from) * static_cast<std::size_t>(params_.candidates) + s;
  }
  return kNoSlot;
}

double Colony::tau(NodeIndex from, NodeIndex to) const {
  const std::size_t k = slot(from, to);
  return k == kNoSlot ? tau_off_ : tau_[k];
}

double Colony::quality(Score score) const { return static_cast<double>(score) / score_bound_; }

void Colony::set_limits(Score best_score) {
  tau_max_ = std::max(quality(best_score), 1e-3) / params_.rho;
  // p_best is the chance that an ant, once the colony has converged, builds the best solution
  // again; Stützle & Hoos derive tau_min from it over n decisions of ~avg choices each.
  const double decisions = std::max(2.0, static_cast<double>(instance_->reachable_targets().size()));
  const double root = std::pow(params_.p_best, 1.0 / decisions);
  const double average_choices = std::max(2.0, static_cast<double>(params_.candidates) / 2.0);
  tau_min_ = tau_max_ * (1.0 - root) / ((average_choices - 1.0) * root);
  tau_min_ = std::min(tau_min_, tau_max_);
}

void Colony::reset(Score best_score) {
  set_limits(best_score);
  std::fill(tau_.begin(), tau_.end(), tau_max_);
  tau_off_ = tau_max_;
}

void Colony::update(const Plan& plan, Score best_score) {
  set_limits(best_score);
  for (double& value : tau_) value *= 1.0 - params_.rho;
  tau_off_ *= 1.0 - params_.rho;
  const double deposit = quality(plan.score());
  const NodeIndex end = instance_->end_depot();
  // Deposits on arcs outside the candidate tables (sparse mode) are dropped: no ant reads them.
  const auto deposit_on = [&](NodeIndex from, NodeIndex to) {
    const std::size_t k = slot(from, to);
    if (k != kNoSlot) tau_[k] += deposit;
  };
  for (int r = 0; r < plan.num_routes(); ++r) {
    NodeIndex previous = Instance::start_depot();
    for (NodeIndex node : plan.route(r)) {
      deposit_on(previous, node);
      // Target-to-target arcs count both ways: local search reverses segments freely.
      if (previous != Instance::start_depot()) deposit_on(node, previous);
      previous = node;
    }
    if (!plan.route(r).empty()) deposit_on(previous, end);
  }
  for (double& value : tau_) value = std::clamp(value, tau_min_, tau_max_);
  tau_off_ = std::clamp(tau_off_, tau_min_, tau_max_);
}

void Colony::prepare() {
  for (std::size_t k = 0; k < tau_.size(); ++k) {
    const double tau_power = params_.alpha == 1.0 ? tau_[k] : std::pow(tau_[k], params_.alpha);
    weight_[k] = tau_power * eta_power_[k];
  }
}

Plan Colony::construct(Rng& rng) const {
  const Instance& instance = *instance_;
  Plan plan(instance);
  const NodeIndex end = instance.end_depot();
  std::vector<NodeIndex> choices;
  std::vector<double> weights;
  std::vector<char> taken(static_cast<std::size_t>(instance.num_nodes()), 0);
  long long steps = 0;
  bool stopped = false;
  for (int r = 0; r < plan.num_routes(); ++r) {
    std::vector<NodeIndex> route;
    NodeIndex current = Instance::start_depot();
    Distance flown = 0.0;
    while (true) {
      // An ant on 100 000 targets takes seconds (its fallback scans): it stops at the deadline,
      // with the routes so far (feasible).
      if (++steps % 64 == 0 && deadline_ != nullptr && deadline_->expired()) {
        stopped = true;
        break;
      }
      const auto feasible = [&](NodeIndex j) {
        return !taken[static_cast<std::size_t>(j)] &&
               fits_range(flown + instance.distance(current, j) + instance.distance(j, end),
                          instance.flight_range());
      };
      choices.clear();
      weights.clear();
      const auto& candidates = candidates_[static_cast<std::size_t>(current)];
      for (std::size_t s = 0; s < candidates.size(); ++s) {
        const NodeIndex j = candidates[s];
        if (!feasible(j)) continue;
        choices.push_back(j);
        weights.push_back(sparse_ ? weight_[static_cast<std::size_t>(current) * static_cast<std::size_t>(params_.candidates) + s]
                                  : weight_[index(current, j)]);
      }
      if (choices.empty()) {
        // No candidate fits: fall back to every unrouted target that still fits.
        for (NodeIndex j : plan.unrouted()) {
          if (instance.score(j) > 0 && feasible(j)) choices.push_back(j);
        }
        std::sort(choices.begin(), choices.end());
        // Arcs off the candidate tables all carry tau_off (never deposited on).
        const double off_tau_power = params_.alpha == 1.0 ? tau_off_ : std::pow(tau_off_, params_.alpha);
        for (NodeIndex j : choices) {
          weights.push_back(sparse_ ? off_tau_power * eta_power(current, j) : weight_[index(current, j)]);
        }
      }
      if (choices.empty()) break;
      double total = 0.0;
      for (double w : weights) total += w;
      NodeIndex next = choices.back();
      if (total > 0.0 && std::isfinite(total)) {
        double pick = rng.uniform() * total;
        for (std::size_t k = 0; k < choices.size(); ++k) {
          pick -= weights[k];
          if (pick < 0.0) {
            next = choices[k];
            break;
          }
        }
      } else {
        next = choices[rng.below(choices.size())];
      }
      flown += instance.distance(current, next);
      route.push_back(next);
      taken[static_cast<std::size_t>(next)] = 1;
      current = next;
    }
    plan.assign(r, std::move(route));
    if (stopped) break;
  }
  return plan;
}

}  // namespace uavcover::mmas_ls
