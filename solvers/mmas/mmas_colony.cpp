#include "solvers/mmas/mmas_colony.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include "solvers/neighbour_lists.h"
#include "solvers/working_memory.h"

namespace uavcover {
namespace {

// Roulette wheel (Eq. 1): the candidate k with P_k <= draw < P_k+1, where P_k is the sum of the
// weights of the candidates before k and draw is uniform in [0, total). The weights are read again
// from the row (cheaper than storing them during the scan, since the wheel stops halfway on
// average); whole blocks of four are skipped with one addition on the running sum. The pick
// always has a positive weight.
std::size_t roulette_pick(const double* weight_row, const NodeIndex* candidates, std::size_t count,
                          double draw) {
  const auto weight = [&](std::size_t k) {
    return weight_row[static_cast<std::size_t>(candidates[k])];
  };
  double running = 0.0;
  std::size_t k = 0;
  for (; k + 4 <= count; k += 4) {
    const double block = (weight(k) + weight(k + 1)) + (weight(k + 2) + weight(k + 3));
    if (running + block > draw) break;
    running += block;
  }
  for (; k < count; ++k) {
    running += weight(k);
    if (running > draw) return k;
  }
  // Rounding left the draw just past the last running sum: take the last candidate that can be
  // drawn at all.
  for (k = count; k-- > 0;) {
    if (weight(k) > 0.0) return k;
  }
  return 0;
}

}  // namespace

bool mmas_candidate_restricted(const Instance& instance) {
  return instance.num_targets() > kMmasFullScanMaxTargets;
}

double colony_memory_bytes(const Instance& instance) {
  if (!mmas_candidate_restricted(instance)) return kColonyMatrices * dense_matrix_bytes(instance.num_nodes());
  const double nodes = instance.num_nodes();
  // At most kMmasCandidateArcs arcs per node plus the start depot's row of every target.
  const double arcs = nodes * (kMmasCandidateArcs + 1.0);
  constexpr double kArcBytes = sizeof(NodeIndex) + 5.0 * sizeof(double);
  // The neighbour lists while the rows are built, and per node a row start, d(j, end), a
  // construction target and its flag.
  const double lists = nodes * (kMmasCandidateArcs * sizeof(NodeIndex) + sizeof(std::size_t));
  const double per_node = nodes * (sizeof(std::size_t) + sizeof(Distance) + sizeof(NodeIndex) + 1.0);
  return arcs * kArcBytes + lists + per_node;
}

void check_colony_memory(const Instance& instance) {
  const double bytes = colony_memory_bytes(instance);
  if (bytes <= kWorkingMemoryLimitBytes) return;
  const std::string arcs = mmas_candidate_restricted(instance)
                               ? std::to_string(kMmasCandidateArcs) + " candidate arcs per node"
                               : "every arc (" + std::to_string(kColonyMatrices) + " n x n tables)";
  char text[360];
  std::snprintf(text, sizeof text,
                "mmas keeps trails on %s for the %d nodes of '%s', about %.1f GiB, above the %.0f GiB limit of a "
                "solver's working memory: use --subsample or the nn solver",
                arcs.c_str(),
                instance.num_nodes(), instance.name().c_str(), bytes / double(1ull << 30),
                kWorkingMemoryLimitBytes / double(1ull << 30));
  throw std::invalid_argument(text);
}

void AntSolution::clear() {
  targets.clear();
  route_ends.clear();
  score = 0;
  distance = 0.0;
  fallback_steps = 0;
}

Solution AntSolution::to_solution() const {
  Solution solution;
  int begin = 0;
  for (const int end : route_ends) {
    Route route;
    route.targets.assign(targets.begin() + begin, targets.begin() + end);
    solution.routes.push_back(std::move(route));
    begin = end;
  }
  return solution;
}

MmasColony::MmasColony(const Instance& instance, const MmasParams& params)
    : instance_(instance),
      params_(params),
      num_nodes_(static_cast<std::size_t>(instance.num_nodes())),
      restricted_(mmas_candidate_restricted(instance)) {
  check_colony_memory(instance);
  const NodeIndex end = instance.end_depot();
  to_end_.resize(num_nodes_);
  for (NodeIndex node = 0; node <= end; ++node)
    to_end_[static_cast<std::size_t>(node)] = instance.distance(node, end);

  Score largest_score = 0;
  for (NodeIndex target = instance.first_target(); target <= instance.last_target(); ++target) {
    const Score score = instance.score(target);
    largest_score = std::max(largest_score, score);
    if (score > 0 && fits_range(instance.round_trip(target), instance.flight_range())) {
      construction_targets_.push_back(target);
    }
  }
  largest_score_ = largest_score;

  if (restricted_) {
    build_candidate_rows();
  } else {
    matrix_ = instance.dense_distances();
    distances_ = matrix_.data();
    detours_.resize(num_nodes_ * num_nodes_);
    for (std::size_t from = 0; from < num_nodes_; ++from) {
      for (std::size_t to = 0; to < num_nodes_; ++to) {
        detours_[from * num_nodes_ + to] = distances_[from * num_nodes_ + to] + to_end_[to];
      }
    }

    double reference = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < num_nodes_ * num_nodes_; ++k) {
      if (distances_[k] > 0.0) reference = std::min(reference, distances_[k]);
    }
    set_heuristic_reference(reference);

    heuristic_power_.assign(num_nodes_ * num_nodes_, 0.0);
    for (NodeIndex from = 0; from <= end; ++from) {
      for (NodeIndex to = instance.first_target(); to <= instance.last_target(); ++to) {
        heuristic_power_[index(from, to)] = heuristic_power(distances_[index(from, to)], to);
      }
    }
  }

  const Score total = instance.total_score();
  cost_floor_ = total > 0 ? params_.cost_floor / static_cast<double>(total) : 1.0;
  fill_trails(1.0);
}

void MmasColony::set_heuristic_reference(double smallest_positive_distance) {
  // eta = 1/d (Sec. 4.4), scaled by the smallest positive distance d_ref: a constant factor cancels
  // in Eq. 1, and the scaling keeps eta^beta far from overflow and underflow whatever the units.
  // A zero distance (coincident points) counts as d_ref / 1000, so a free target is all but sure to
  // be taken next.
  reference_distance_ = std::isfinite(smallest_positive_distance) ? smallest_positive_distance : 1.0;
  zero_distance_ = reference_distance_ * 1e-3;
}

double MmasColony::heuristic_power(Distance distance, NodeIndex to) const {
  double eta = reference_distance_ / std::max(distance, zero_distance_);
  if (params_.heuristic == MmasHeuristic::score_per_distance && largest_score_ > 0) {
    // s_j / d_ij; with unit scores the factor is 1 and eta is the paper's 1/d.
    eta *= static_cast<double>(instance_.score(to)) / static_cast<double>(largest_score_);
  }
  return std::pow(eta, params_.beta);
}

void MmasColony::build_candidate_rows() {
  const Instance& instance = instance_;
  std::vector<char> constructible(num_nodes_, 0);
  for (const NodeIndex target : construction_targets_) constructible[static_cast<std::size_t>(target)] = 1;
  row_begin_.assign(num_nodes_ + 1, 0);
  arc_head_.reserve(construction_targets_.size() * (kMmasCandidateArcs + 1));

  // The start depot's row: every target an ant may visit, by index (arc() searches it by halving).
  arc_head_ = construction_targets_;
  row_begin_[1] = arc_head_.size();
  // Every other node an ant can stand on: its nearest targets, those an ant may visit. The end
  // depot and the targets no ant visits keep empty rows.
  const bool indexed = NeighbourLists::applies(instance);
  std::optional<NeighbourLists> lists;
  if (indexed) lists.emplace(instance, kMmasCandidateArcs);
  std::vector<std::pair<Distance, NodeIndex>> scratch;
  std::vector<NodeIndex> nearest;
  for (NodeIndex node = 1; node < instance.end_depot(); ++node) {
    if (constructible[static_cast<std::size_t>(node)]) {
      if (indexed) {
        for (const NodeIndex target : lists->of(node)) {
          if (constructible[static_cast<std::size_t>(target)]) arc_head_.push_back(target);
        }
      } else {
        // No spatial index for this distance rule (explicit matrix, GEO): one pass over the
        // targets per node, O(n^2) distances.
        nearest_among(instance, node, construction_targets_, kMmasCandidateArcs, scratch, nearest);
        arc_head_.insert(arc_head_.end(), nearest.begin(), nearest.end());
      }
    }
    row_begin_[static_cast<std::size_t>(node) + 1] = arc_head_.size();
  }
  row_begin_[num_nodes_] = arc_head_.size();
  lists.reset();

  const std::size_t arcs = arc_head_.size();
  arc_distance_.resize(arcs);
  detours_.resize(arcs);
  double reference = std::numeric_limits<double>::infinity();
  for (std::size_t from = 0; from < num_nodes_; ++from) {
    for (std::size_t a = row_begin_[from]; a < row_begin_[from + 1]; ++a) {
      const NodeIndex to = arc_head_[a];
      arc_distance_[a] = instance.distance(static_cast<NodeIndex>(from), to);
      detours_[a] = arc_distance_[a] + to_end_[static_cast<std::size_t>(to)];
      if (arc_distance_[a] > 0.0) reference = std::min(reference, arc_distance_[a]);
    }
  }
  set_heuristic_reference(reference);
  heuristic_power_.resize(arcs);
  for (std::size_t a = 0; a < arcs; ++a) heuristic_power_[a] = heuristic_power(arc_distance_[a], arc_head_[a]);
}

std::ptrdiff_t MmasColony::arc(NodeIndex from, NodeIndex to) const {
  const auto begin = arc_head_.begin() + static_cast<std::ptrdiff_t>(row_begin_[static_cast<std::size_t>(from)]);
  const auto end = arc_head_.begin() + static_cast<std::ptrdiff_t>(row_begin_[static_cast<std::size_t>(from) + 1]);
  // The start depot's row is ordered by target, the others (a few arcs) by distance.
  const auto found = from == Instance::start_depot() ? std::lower_bound(begin, end, to) : std::find(begin, end, to);
  return found != end && *found == to ? found - arc_head_.begin() : -1;
}

double MmasColony::trail(NodeIndex from, NodeIndex to) const {
  if (!restricted_) return trails_[index(from, to)];
  const std::ptrdiff_t at = arc(from, to);
  return at < 0 ? 0.0 : trails_[static_cast<std::size_t>(at)];
}

double MmasColony::cost(Score visited_score) const {
  const Score total = instance_.total_score();
  if (total <= 0) return 1.0;
  const double cost =
      1.0 - static_cast<double>(visited_score) / static_cast<double>(total);  // Eq. 5
  return std::max(cost, cost_floor_);
}

void MmasColony::fill_trails(double tau) {
  trails_.assign(heuristic_power_.size(), tau);
  weights_.resize(heuristic_power_.size());
  refresh_weights();
}

NodeIndex MmasColony::trail_node(NodeIndex node) const {
  if (params_.trails == MmasTrails::symmetric && instance_.closed_tours() &&
      node == instance_.end_depot()) {
    return Instance::start_depot();
  }
  return node;
}

void MmasColony::deposit_on(NodeIndex from, NodeIndex to, double amount) {
  from = trail_node(from);
  to = trail_node(to);
  if (!restricted_) {
    trails_[index(from, to)] += amount;
    if (params_.trails == MmasTrails::symmetric) trails_[index(to, from)] += amount;
    return;
  }
  // Candidate-restricted: an edge outside the candidate arcs (a fallback step, a return leg with
  // directed trails) has no trail to deposit on.
  const auto deposit_on_arc = [&](NodeIndex tail, NodeIndex head) {
    const std::ptrdiff_t at = arc(tail, head);
    if (at >= 0) trails_[static_cast<std::size_t>(at)] += amount;
  };
  deposit_on_arc(from, to);
  if (params_.trails == MmasTrails::symmetric) deposit_on_arc(to, from);
}

void MmasColony::update_trails(const AntSolution& solution, double deposit, double tau_min,
                               double tau_max) {
  evaporate_trails();
  deposit_on_routes(solution, deposit);
  clamp_trails(tau_min, tau_max);
}

void MmasColony::evaporate_trails() {
  const double persistence = 1.0 - params_.rho;
  for (double& tau : trails_) tau *= persistence;  // Eq. 7, on every edge
}

void MmasColony::deposit_on_routes(const AntSolution& solution, double deposit) {
  // Eq. 8: the solution deposits on each edge it flies, return legs included.
  int begin = 0;
  for (const int end : solution.route_ends) {
    NodeIndex previous = Instance::start_depot();
    for (int k = begin; k < end; ++k) {
      const NodeIndex target = solution.targets[static_cast<std::size_t>(k)];
      deposit_on(previous, target, deposit);
      previous = target;
    }
    if (end > begin) deposit_on(previous, instance_.end_depot(), deposit);
    begin = end;
  }
}

void MmasColony::clamp_trails(double tau_min, double tau_max) {
  for (double& tau : trails_) tau = std::clamp(tau, tau_min, tau_max);
  refresh_weights();
}

void MmasColony::refresh_weights() {
  // Once per trail update rather than once per candidate: the construction loop then only reads
  // and sums, with no pow.
  const std::size_t size = trails_.size();
  if (params_.alpha == 1.0) {
    for (std::size_t k = 0; k < size; ++k) weights_[k] = trails_[k] * heuristic_power_[k];
  } else if (params_.alpha == 0.0) {
    for (std::size_t k = 0; k < size; ++k) weights_[k] = heuristic_power_[k];
  } else {
    for (std::size_t k = 0; k < size; ++k) {
      weights_[k] = heuristic_power_[k] == 0.0
                        ? 0.0
                        : std::pow(trails_[k], params_.alpha) * heuristic_power_[k];
    }
  }
}

double MmasColony::min_trail() const { return *std::min_element(trails_.begin(), trails_.end()); }
double MmasColony::max_trail() const { return *std::max_element(trails_.begin(), trails_.end()); }

MmasColony::TrailSpread MmasColony::trail_spread() const {
  std::vector<double> values;
  if (restricted_) {
    values = trails_;  // every candidate arc leads into a target from another node
  } else {
    values.reserve(num_nodes_ * num_nodes_);
    for (NodeIndex from = 0; from <= instance_.end_depot(); ++from) {
      for (NodeIndex to = instance_.first_target(); to <= instance_.last_target(); ++to) {
        if (from != to) values.push_back(trails_[index(from, to)]);
      }
    }
  }
  if (values.empty()) return {0.0, 0.0, 0.0, 0.0};
  std::sort(values.begin(), values.end());
  const auto at = [&](double share) {
    return values[static_cast<std::size_t>(share * static_cast<double>(values.size() - 1))];
  };
  return {values.front(), at(0.5), at(0.9), values.back()};
}

AntScratch MmasColony::make_scratch() const {
  AntScratch scratch;
  scratch.candidates.resize(construction_targets_.size());
  scratch.visited.assign(num_nodes_, 0);
  if (restricted_) scratch.row_choices.resize(construction_targets_.size());
  return scratch;
}

void MmasColony::construct(Rng& rng, AntScratch& scratch, AntSolution& out) const {
  if (restricted_) {
    construct_restricted(rng, scratch, out);
    return;
  }
  out.clear();
  out.targets.reserve(construction_targets_.size());
  out.route_ends.reserve(static_cast<std::size_t>(instance_.uavs()));
  std::fill(scratch.visited.begin(), scratch.visited.end(), 0);
  NodeIndex* const candidates = scratch.candidates.data();
  // The range test on the precomputed detour d_ij + d_j,end, one load instead of two. Summed in
  // that order rather than in flight order ((flown + d_ij) + d_j,end) it may differ by a few ulps,
  // so it is made stricter than fits_range by 1e-12 of the limit: every route built fits the
  // range exactly as the validator sums it, at the price of refusing targets within 1e-12 of it.
  const Distance range = instance_.flight_range();
  const Distance limit = range + kRangeRelativeTolerance * range + kRangeAbsoluteTolerance;
  const Distance surely_fits = limit - 1e-12 * limit;

  for (int uav = 0; uav < instance_.uavs(); ++uav) {
    // A fresh UAV with the full range; its memory M_k starts as the visited targets.
    std::size_t count = 0;
    for (const NodeIndex target : construction_targets_) {  // branch-free, as below
      candidates[count] = target;
      count += scratch.visited[static_cast<std::size_t>(target)] ? 0 : 1;
    }
    if (count == 0) break;  // every reachable target is covered: later UAVs stay at the base

    NodeIndex current = Instance::start_depot();
    Distance flown = 0.0;
    while (true) {
      const Distance* const distance_row = distances_ + index(current, 0);
      const Distance* const detour_row = detours_.data() + index(current, 0);
      const double* const weight_row = weights_.data() + index(current, 0);
      // Drop the targets this UAV can no longer reach and still get home (they join M_k: by the
      // triangle inequality a target out of reach now stays out of reach for the rest of this
      // UAV's flight), and sum the others' weights tau^alpha * eta^beta (Eq. 1).
      // Branch-free compaction: every candidate is written at the next free place, and the place
      // advances only when it fits, so the late, unpredictable drops cost no mispredictions. Two
      // candidates per round on two partial sums, so that the additions overlap.
      std::size_t kept = 0;
      double even_sum = 0.0;
      double odd_sum = 0.0;
      std::size_t k = 0;
      for (; k + 2 <= count; k += 2) {
        // Every load of the round before any store: the stores cannot delay them.
        const NodeIndex first = candidates[k];
        const NodeIndex second = candidates[k + 1];
        const double first_weight = weight_row[static_cast<std::size_t>(first)];
        const double second_weight = weight_row[static_cast<std::size_t>(second)];
        const bool first_fits = flown + detour_row[static_cast<std::size_t>(first)] <= surely_fits;
        const bool second_fits =
            flown + detour_row[static_cast<std::size_t>(second)] <= surely_fits;
        even_sum += first_fits ? first_weight : 0.0;
        odd_sum += second_fits ? second_weight : 0.0;
        candidates[kept] = first;
        kept += first_fits ? 1 : 0;
        candidates[kept] = second;
        kept += second_fits ? 1 : 0;
      }
      if (k < count) {
        const NodeIndex last = candidates[k];
        const double last_weight = weight_row[static_cast<std::size_t>(last)];
        const bool last_fits = flown + detour_row[static_cast<std::size_t>(last)] <= surely_fits;
        even_sum += last_fits ? last_weight : 0.0;
        candidates[kept] = last;
        kept += last_fits ? 1 : 0;
      }
      count = kept;
      if (count == 0) break;  // back to the depot
      const double total = even_sum + odd_sum;

      std::size_t chosen = 0;
      if (total > 0.0 && total < std::numeric_limits<double>::infinity()) {
        chosen = roulette_pick(weight_row, candidates, count, rng.uniform() * total);
      } else {
        // Every weight underflowed to 0 (or overflowed): the limit of Eq. 1 is the nearest target.
        for (std::size_t other = 1; other < count; ++other) {
          if (distance_row[static_cast<std::size_t>(candidates[other])] <
              distance_row[static_cast<std::size_t>(candidates[chosen])]) {
            chosen = other;
          }
        }
      }

      const NodeIndex next = candidates[chosen];
      candidates[chosen] = candidates[--count];
      scratch.visited[static_cast<std::size_t>(next)] = 1;
      out.targets.push_back(next);
      out.score += instance_.score(next);
      flown += distance_row[static_cast<std::size_t>(next)];
      current = next;
    }
    // No target at all: a later UAV, with the same range from the same depot, would find none
    // either.
    if (current == Instance::start_depot()) break;
    out.route_ends.push_back(static_cast<int>(out.targets.size()));
    out.distance += flown + to_end_[static_cast<std::size_t>(current)];
  }
}

void MmasColony::construct_restricted(Rng& rng, AntScratch& scratch, AntSolution& out) const {
  out.clear();
  out.targets.reserve(construction_targets_.size());
  out.route_ends.reserve(static_cast<std::size_t>(instance_.uavs()));
  std::fill(scratch.visited.begin(), scratch.visited.end(), 0);
  NodeIndex* const pool = scratch.candidates.data();
  NodeIndex* const choices = scratch.row_choices.data();
  const auto visited = [&](NodeIndex node) { return scratch.visited[static_cast<std::size_t>(node)] != 0; };
  // The range test of construct(), on the same detour sums.
  const Distance range = instance_.flight_range();
  const Distance limit = range + kRangeRelativeTolerance * range + kRangeAbsoluteTolerance;
  const Distance surely_fits = limit - 1e-12 * limit;

  for (int uav = 0; uav < instance_.uavs(); ++uav) {
    // The UAV's pool for the fallback: the targets not yet visited; those found out of reach
    // leave it for the rest of the flight (as in construct(), by the triangle inequality).
    std::size_t count = 0;
    for (const NodeIndex target : construction_targets_) {
      pool[count] = target;
      count += visited(target) ? 0 : 1;
    }
    if (count == 0) break;

    NodeIndex current = Instance::start_depot();
    Distance flown = 0.0;
    while (true) {
      // Eq. 1 over the current node's candidate arcs that lead to an unvisited target in reach.
      const std::size_t begin = row_begin_[static_cast<std::size_t>(current)];
      const std::size_t row_size = row_begin_[static_cast<std::size_t>(current) + 1] - begin;
      const NodeIndex* const heads = arc_head_.data() + begin;
      const Distance* const detour_row = detours_.data() + begin;
      const double* const weight_row = weights_.data() + begin;
      std::size_t fitting = 0;
      double total = 0.0;
      for (std::size_t a = 0; a < row_size; ++a) {
        const bool fits = !visited(heads[a]) && flown + detour_row[a] <= surely_fits;
        total += fits ? weight_row[a] : 0.0;
        choices[fitting] = static_cast<NodeIndex>(a);
        fitting += fits ? 1 : 0;
      }

      NodeIndex next = -1;
      Distance step = 0.0;
      if (fitting > 0) {
        std::size_t chosen = 0;
        if (total > 0.0 && total < std::numeric_limits<double>::infinity()) {
          chosen = roulette_pick(weight_row, choices, fitting, rng.uniform() * total);
        } else {  // every weight underflowed (or overflowed): the nearest, as in construct()
          const Distance* const distance_row = arc_distance_.data() + begin;
          for (std::size_t other = 1; other < fitting; ++other) {
            if (distance_row[choices[other]] < distance_row[choices[chosen]]) chosen = other;
          }
        }
        const std::size_t at = begin + static_cast<std::size_t>(choices[chosen]);
        next = arc_head_[at];
        step = arc_distance_[at];
      } else {
        // No candidate arc fits: the nearest feasible unvisited target (the first of equally near
        // ones in the pool), or home when there is none. A departure from the paper, only here.
        std::size_t kept = 0;
        Distance nearest = std::numeric_limits<Distance>::infinity();
        for (std::size_t k = 0; k < count; ++k) {
          const NodeIndex target = pool[k];
          if (visited(target)) continue;
          const Distance distance = instance_.distance(current, target);
          if (!(flown + (distance + to_end_[static_cast<std::size_t>(target)]) <= surely_fits)) continue;
          pool[kept++] = target;
          if (distance < nearest) {
            nearest = distance;
            next = target;
          }
        }
        count = kept;
        if (next < 0) break;  // back to the depot
        step = nearest;
        ++out.fallback_steps;
      }
      scratch.visited[static_cast<std::size_t>(next)] = 1;
      out.targets.push_back(next);
      out.score += instance_.score(next);
      flown += step;
      current = next;
    }
    if (current == Instance::start_depot()) break;
    out.route_ends.push_back(static_cast<int>(out.targets.size()));
    out.distance += flown + to_end_[static_cast<std::size_t>(current)];
  }
}

}  // namespace uavcover
