#include "models/instance.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <unordered_set>

namespace uavcover {

const char* to_string(InstanceFormat format) {
  switch (format) {
    case InstanceFormat::tsplib: return "tsplib";
    case InstanceFormat::chao: return "chao";
    case InstanceFormat::generated: return "generated";
  }
  return "unknown";
}

std::optional<NodeIndex> Instance::target_with_source_id(SourceId id) const {
  for (NodeIndex node = first_target(); node <= last_target(); ++node) {
    if (source_id(node) == id) return node;
  }
  return std::nullopt;
}

std::vector<NodeIndex> Instance::reachable_targets() const {
  std::vector<NodeIndex> reachable;
  for (NodeIndex node = first_target(); node <= last_target(); ++node) {
    if (fits_range(round_trip(node), flight_range_)) reachable.push_back(node);
  }
  return reachable;
}

void check_fleet(int uavs, Distance flight_range) {
  if (uavs < 1) {
    throw std::invalid_argument("number of UAVs must be at least 1, got " + std::to_string(uavs));
  }
  if (!std::isfinite(flight_range) || flight_range <= 0.0) {
    throw std::invalid_argument("flight range must be a positive finite number, got " +
                                std::to_string(flight_range));
  }
}

Instance Instance::with_fleet(int uavs, Distance flight_range) const& {
  return Instance(*this).with_fleet(uavs, flight_range);
}

Instance Instance::with_fleet(int uavs, Distance flight_range) && {
  check_fleet(uavs, flight_range);
  uavs_ = uavs;
  flight_range_ = flight_range;
  return std::move(*this);
}

namespace {

std::string gib_text(double bytes) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f GiB", bytes / double(1ull << 30));
  return text;
}

}  // namespace

double dense_matrix_bytes(std::int64_t nodes) {
  return 8.0 * static_cast<double>(nodes) * static_cast<double>(nodes);
}

std::string instance_size_problem(std::int64_t nodes, bool explicit_matrix) {
  // Node indices are 32-bit; far below that the memory limit applies anyway.
  const double bytes = explicit_matrix ? 2.0 * dense_matrix_bytes(nodes)
                                       : kBytesPerCoordinateNode * static_cast<double>(nodes);
  if (bytes <= kInstanceMemoryLimitBytes) return {};
  const std::string n = std::to_string(nodes);
  if (explicit_matrix) {
    return n + " nodes with an explicit " + n + " x " + n + " distance matrix need about " + gib_text(bytes) +
           " to read, above the " + gib_text(kInstanceMemoryLimitBytes) +
           " limit: use an instance with fewer nodes, or coordinates";
  }
  return n + " nodes need about " + gib_text(bytes) + " to read, above the " + gib_text(kInstanceMemoryLimitBytes) +
         " limit: use an instance with fewer nodes";
}

DistanceMatrix Instance::dense_distances() const {
  const double bytes = dense_matrix_bytes(num_nodes());
  if (bytes > kDenseMatrixLimitBytes) {
    const std::string n = std::to_string(num_nodes());
    throw std::invalid_argument("a dense " + n + " x " + n + " distance matrix for '" + name_ + "' needs " +
                                gib_text(bytes) + ", above the " + gib_text(kDenseMatrixLimitBytes) +
                                " limit (16384 nodes): use --subsample or a solver that needs no matrix (nn)");
  }
  if (matrix_) return *matrix_;
  const auto n = static_cast<Eigen::Index>(num_nodes());
  DistanceMatrix matrix(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < n; ++j) {
      matrix(i, j) = rule_distance(static_cast<NodeIndex>(i), static_cast<NodeIndex>(j));
    }
  }
  return matrix;
}

Instance restricted_to_targets(const Instance& instance, const std::vector<NodeIndex>& targets, std::string name) {
  std::vector<NodeIndex> kept{Instance::start_depot()};
  for (const NodeIndex target : targets) {
    if (!instance.is_target(target) || target <= kept.back()) {
      throw std::invalid_argument("restricted_to_targets: targets must be ascending targets of " + instance.name());
    }
    kept.push_back(target);
  }
  kept.push_back(instance.end_depot());
  InstanceBuilder builder;
  builder.name(std::move(name))
      .source_path(instance.source_path())
      .format(instance.format())
      .fleet(instance.uavs(), instance.flight_range())
      .closed_tours(instance.closed_tours());
  for (const NodeIndex node : kept) {
    if (instance.has_coordinates()) {
      builder.add_node(instance.source_id(node), instance.coordinates(node), instance.score(node));
    } else {
      builder.add_node(instance.source_id(node), instance.score(node));
    }
  }
  if (instance.explicit_distances()) {
    // Copied from the matrix, so rounded and explicit distances survive.
    const auto n = static_cast<Eigen::Index>(kept.size());
    DistanceMatrix distances(n, n);
    for (Eigen::Index i = 0; i < n; ++i) {
      for (Eigen::Index j = 0; j < n; ++j) {
        distances(i, j) = instance.distance(kept[static_cast<std::size_t>(i)], kept[static_cast<std::size_t>(j)]);
      }
    }
    builder.distances(std::move(distances));
  } else {
    // The same rule on the same coordinates gives the same distances (the depots stay first and last).
    builder.distance_rule(instance.distance_rule());
  }
  return std::move(builder).build();
}

Instance Instance::renamed(std::string name) const {
  Instance copy = *this;
  copy.name_ = std::move(name);
  return copy;
}

InstanceBuilder& InstanceBuilder::name(std::string value) {
  name_ = std::move(value);
  return *this;
}
InstanceBuilder& InstanceBuilder::source_path(std::string value) {
  source_path_ = std::move(value);
  return *this;
}
InstanceBuilder& InstanceBuilder::format(InstanceFormat value) {
  format_ = value;
  return *this;
}
InstanceBuilder& InstanceBuilder::add_node(SourceId source_id, Point where, Score score) {
  if (!source_ids_.empty() && !with_coordinates_) {
    throw std::invalid_argument("nodes must all have coordinates or none");
  }
  source_ids_.push_back(source_id);
  coordinates_.push_back(where);
  scores_.push_back(score);
  return *this;
}
InstanceBuilder& InstanceBuilder::add_node(SourceId source_id, Score score) {
  if (!source_ids_.empty() && with_coordinates_) {
    throw std::invalid_argument("nodes must all have coordinates or none");
  }
  with_coordinates_ = false;
  source_ids_.push_back(source_id);
  scores_.push_back(score);
  return *this;
}
InstanceBuilder& InstanceBuilder::distances(DistanceMatrix matrix) {
  distances_ = std::move(matrix);
  return *this;
}
InstanceBuilder& InstanceBuilder::distance_rule(DistanceRule rule) {
  rule_ = rule;
  return *this;
}
InstanceBuilder& InstanceBuilder::fleet(int uavs, Distance flight_range) {
  uavs_ = uavs;
  flight_range_ = flight_range;
  return *this;
}
InstanceBuilder& InstanceBuilder::closed_tours(bool value) {
  closed_tours_ = value;
  return *this;
}

Instance InstanceBuilder::build() const& {
  std::optional<DistanceMatrix> distances = distances_;
  return build_from(distances);
}

Instance InstanceBuilder::build() && { return build_from(distances_); }

Instance InstanceBuilder::build_from(std::optional<DistanceMatrix>& distances) const {
  const std::size_t nodes = source_ids_.size();
  if (nodes < 2) throw std::invalid_argument("an instance needs a start and an end depot");
  const bool explicit_matrix = distances.has_value();
  if (const std::string problem = instance_size_problem(static_cast<std::int64_t>(nodes), explicit_matrix);
      !problem.empty()) {
    throw std::invalid_argument(problem);
  }
  check_fleet(uavs_, flight_range_);

  Instance instance;
  instance.name_ = name_.empty() ? std::string("unnamed") : name_;
  instance.source_path_ = source_path_;
  instance.format_ = format_;
  instance.source_ids_ = source_ids_;
  instance.scores_ = scores_;
  instance.uavs_ = uavs_;
  instance.flight_range_ = flight_range_;

  if (with_coordinates_) {
    for (const Point& p : coordinates_) {
      if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
        throw std::invalid_argument("coordinates must be finite numbers");
      }
      // Distances on demand are not checked one by one: bounded coordinates keep every one finite.
      if (std::abs(p.x) > kMaxCoordinate || std::abs(p.y) > kMaxCoordinate) {
        throw std::invalid_argument("coordinates must be within +-1e150, got (" + std::to_string(p.x) + ", " +
                                    std::to_string(p.y) + ")");
      }
    }
    instance.coordinates_ = coordinates_;
  }
  const auto n = static_cast<Eigen::Index>(nodes);
  if (distances) {
    if (distances->rows() != n || distances->cols() != n) {
      throw std::invalid_argument("distance matrix is " + std::to_string(distances->rows()) + "x" +
                                  std::to_string(distances->cols()) + " for " + std::to_string(nodes) + " nodes");
    }
    for (Eigen::Index i = 0; i < n; ++i) {
      for (Eigen::Index j = 0; j < n; ++j) {
        const Distance d = (*distances)(i, j);
        if (!std::isfinite(d) || d < 0.0) {
          throw std::invalid_argument("distances must be finite and non-negative");
        }
      }
    }
    instance.matrix_ = std::make_shared<const DistanceMatrix>(std::move(*distances));
  } else if (with_coordinates_) {
    instance.rule_ = rule_;
    if (n <= kKeptMatrixNodes) instance.matrix_ = std::make_shared<const DistanceMatrix>(instance.dense_distances());
  } else {
    throw std::invalid_argument("an instance without coordinates needs a distance matrix");
  }
  if (instance.matrix_) {
    instance.table_ = instance.matrix_->data();
    instance.table_stride_ = static_cast<std::size_t>(instance.matrix_->cols());
  }

  std::unordered_set<SourceId> seen;
  instance.total_score_ = 0;
  instance.unit_scores_ = true;
  for (std::size_t k = 1; k + 1 < nodes; ++k) {
    if (scores_[k] < 0) throw std::invalid_argument("scores must be non-negative");
    if (scores_[k] > kMaxTotalScore - instance.total_score_) {
      throw std::invalid_argument("the targets' scores add up to more than 2^53 = " + std::to_string(kMaxTotalScore) +
                                  ", the largest total a solution file's reader holds exactly");
    }
    if (!seen.insert(source_ids_[k]).second) {
      throw std::invalid_argument("duplicate target id " + std::to_string(source_ids_[k]));
    }
    instance.total_score_ += scores_[k];
    if (scores_[k] != 1) instance.unit_scores_ = false;
  }
  if (scores_.front() != 0 || scores_.back() != 0) {
    throw std::invalid_argument("depots must have score 0");
  }

  const auto last = static_cast<NodeIndex>(nodes - 1);
  instance.closed_tours_ =
      closed_tours_.value_or(instance.distance(0, last) == 0.0 && instance.distance(last, 0) == 0.0);

  instance.critical_distance_ = 0.0;
  for (NodeIndex node = instance.first_target(); node <= instance.last_target(); ++node) {
    instance.critical_distance_ = std::max(instance.critical_distance_, instance.round_trip(node));
  }
  return instance;
}

}  // namespace uavcover
