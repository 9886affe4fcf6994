#include "solvers/neighbour_lists.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>

#include <nanoflann.hpp>

namespace uavcover {
namespace {

// The instance's targets as nanoflann's dataset: point k is target first_target() + k.
struct TargetCloud {
  const Instance* instance;
  std::size_t kdtree_get_point_count() const { return static_cast<std::size_t>(instance->num_targets()); }
  double kdtree_get_pt(std::size_t k, std::size_t dim) const {
    const Point p = instance->coordinates(instance->first_target() + static_cast<NodeIndex>(k));
    return dim == 0 ? p.x : p.y;
  }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};

using TargetTree =
    nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, TargetCloud>, TargetCloud, 2, std::uint32_t>;

// A lower bound on the instance distance to any point at squared plane distance >= `squared`. The
// tree sums squares in its own order, so the bound gives up 1e-12 of it: far more than the few ulps
// the two computations can differ by. Every rounding rule is non-decreasing, so it keeps the bound.
Distance distance_lower_bound(const DistanceRule& rule, double squared) {
  const double plane = std::sqrt(std::max(squared, 0.0)) * (1.0 - 1e-12);
  const double real = rule.metric == CoordinateMetric::att ? plane / std::sqrt(10.0) * (1.0 - 1e-12) : plane;
  return round_distance(real, rule.rounding);
}

}  // namespace

bool NeighbourLists::applies(const Instance& instance) {
  return !instance.explicit_distances() && instance.distance_rule().metric != CoordinateMetric::geo;
}

NeighbourLists::NeighbourLists(const Instance& instance, int per_node) {
  if (!applies(instance)) throw std::invalid_argument("neighbour lists need a Euclidean or ATT distance rule");
  const auto nodes = static_cast<std::size_t>(instance.num_nodes());
  const auto targets = static_cast<std::size_t>(instance.num_targets());
  begin_.assign(nodes + 1, 0);
  if (targets == 0 || per_node <= 0) return;
  const TargetCloud cloud{&instance};
  TargetTree tree(2, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(16));
  tree.buildIndex();

  // One more than asked, for the query node itself when it is a target.
  const std::size_t asked = std::min(targets, static_cast<std::size_t>(per_node) + 1);
  std::vector<std::uint32_t> found(asked);
  std::vector<double> squared(asked);
  std::vector<std::pair<Distance, NodeIndex>> list;
  targets_.reserve(nodes * std::min(asked, static_cast<std::size_t>(per_node)));
  for (std::size_t v = 0; v < nodes; ++v) {
    const auto node = static_cast<NodeIndex>(v);
    const Point p = instance.coordinates(node);
    const double query[2] = {p.x, p.y};
    const std::size_t count = tree.knnSearch(query, asked, found.data(), squared.data());
    list.clear();
    for (std::size_t k = 0; k < count; ++k) {
      const NodeIndex target = instance.first_target() + static_cast<NodeIndex>(found[k]);
      if (target != node) list.emplace_back(instance.distance(node, target), target);
    }
    std::sort(list.begin(), list.end());
    // Every target left out of the tree's answer lies at squared distance >= the largest one in
    // it; when nothing was left out, the whole list is certain.
    const bool complete = count == targets;
    const Distance bound = complete || count == 0 ? 0.0 : distance_lower_bound(instance.distance_rule(), squared[count - 1]);
    std::size_t kept = 0;
    while (kept < list.size() && kept < static_cast<std::size_t>(per_node) && (complete || list[kept].first < bound)) {
      targets_.push_back(list[kept].second);
      ++kept;
    }
    begin_[v + 1] = targets_.size();
  }
}

void nearest_among(const Instance& instance, NodeIndex node, std::span<const NodeIndex> candidates, int count,
                   std::vector<std::pair<Distance, NodeIndex>>& scratch, std::vector<NodeIndex>& nearest) {
  scratch.clear();
  for (const NodeIndex target : candidates) {
    if (target != node) scratch.emplace_back(instance.distance(node, target), target);
  }
  const std::size_t keep = std::min(scratch.size(), static_cast<std::size_t>(std::max(count, 0)));
  // Pairs compare by distance, then index: the order the k-d tree lists use.
  std::partial_sort(scratch.begin(), scratch.begin() + static_cast<std::ptrdiff_t>(keep), scratch.end());
  nearest.clear();
  for (std::size_t k = 0; k < keep; ++k) nearest.push_back(scratch[k].second);
}

}  // namespace uavcover
