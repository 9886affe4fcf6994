#pragma once
// The problem instance: depots, targets, distances and the fleet. Immutable once built; every
// invariant is checked once, in InstanceBuilder::build().
//
// Distances come from one of two places behind the same distance(i, j): a coordinate instance keeps
// its coordinates and a DistanceRule and computes each distance on demand (O(n) memory), an
// explicit instance keeps its n x n matrix. Small coordinate instances also keep the matrix the
// rule gives, so the solvers' inner loops read a table there, as they always did.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "models/distance_rule.h"
#include "models/types.h"

namespace uavcover {

using DistanceMatrix = Eigen::Matrix<Distance, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

enum class InstanceFormat { tsplib, chao, generated };
const char* to_string(InstanceFormat format);

class Instance {
 public:
  const std::string& name() const { return name_; }
  // Where it was read from; empty for generated instances.
  const std::string& source_path() const { return source_path_; }
  InstanceFormat format() const { return format_; }

  int num_targets() const { return static_cast<int>(scores_.size()) - 2; }
  int num_nodes() const { return static_cast<int>(scores_.size()); }
  static constexpr NodeIndex start_depot() { return 0; }
  NodeIndex end_depot() const { return num_nodes() - 1; }
  NodeIndex first_target() const { return 1; }
  NodeIndex last_target() const { return num_nodes() - 2; }
  bool is_target(NodeIndex node) const { return node >= 1 && node <= last_target(); }
  // Closed tours: start and end depot are the same place (TSPLIB, Chao set 7).
  bool closed_tours() const { return closed_tours_; }

  bool has_coordinates() const { return !coordinates_.empty(); }
  Point coordinates(NodeIndex node) const { return coordinates_[static_cast<std::size_t>(node)]; }

  Score score(NodeIndex node) const { return scores_[static_cast<std::size_t>(node)]; }
  Score total_score() const { return total_score_; }
  // True when every target scores 1 (the UAV coverage problem proper).
  bool unit_scores() const { return unit_scores_; }

  SourceId source_id(NodeIndex node) const { return source_ids_[static_cast<std::size_t>(node)]; }
  // The target with this source id, if there is one (depots are not targets).
  std::optional<NodeIndex> target_with_source_id(SourceId id) const;

  Distance distance(NodeIndex from, NodeIndex to) const {
    // The kept table is read through a raw pointer: this is the solvers' innermost call, and going
    // through the shared_ptr and Eigen's accessor cost up to a quarter of mmas-ls's move sweeps.
    if (table_ != nullptr) [[likely]] {
      return table_[static_cast<std::size_t>(from) * table_stride_ + static_cast<std::size_t>(to)];
    }
    return rule_distance(from, to);
  }
  // The kept table's row of `from` (row[to] == distance(from, to)), or null when the distances
  // come from the rule on demand (large instances): for scans that read many distances from one node.
  const Distance* distance_row(NodeIndex from) const {
    return table_ == nullptr ? nullptr : table_ + static_cast<std::size_t>(from) * table_stride_;
  }
  // True when the distances are an explicit matrix (from the file or the builder), not a rule on
  // coordinates.
  bool explicit_distances() const { return !rule_; }
  // The rule on coordinates; only when !explicit_distances().
  const DistanceRule& distance_rule() const { return *rule_; }
  // Every distance as a dense n x n matrix, for code that wants a table (the exact MIP, MMAS): a
  // copy of the kept matrix, or the rule evaluated n² times. Throws std::invalid_argument, with
  // the memory it would take, above kDenseMatrixLimitBytes.
  DistanceMatrix dense_distances() const;

  int uavs() const { return uavs_; }
  Distance flight_range() const { return flight_range_; }

  // Length of the shortest route that visits `target` alone: d(start, i) + d(i, end).
  Distance round_trip(NodeIndex target) const {
    return distance(start_depot(), target) + distance(target, end_depot());
  }
  // CD: the longest single-target round trip, max_i d(s,i) + d(i,e) (= 2·max d(base,i) with one
  // base). With FR >= CD every target is reachable on its own. 0 when there are no targets.
  Distance critical_distance() const { return critical_distance_; }
  // Targets whose round trip fits the flight range: no solution can visit any other.
  std::vector<NodeIndex> reachable_targets() const;

  // The same instance with another fleet; checks the fleet like build() does. Copies share the
  // distance matrix (it is immutable).
  Instance with_fleet(int uavs, Distance flight_range) const&;
  Instance with_fleet(int uavs, Distance flight_range) &&;
  // The same instance under another name.
  Instance renamed(std::string name) const;

 private:
  friend class InstanceBuilder;
  Instance() = default;
  Distance rule_distance(NodeIndex from, NodeIndex to) const {
    if (from == to) return 0.0;
    if (rule_->zero_between_depots && (from == 0 || from == end_depot()) && (to == 0 || to == end_depot())) {
      return 0.0;
    }
    return rule_->between(coordinates_[static_cast<std::size_t>(from)], coordinates_[static_cast<std::size_t>(to)]);
  }

  std::string name_;
  std::string source_path_;
  InstanceFormat format_ = InstanceFormat::generated;
  std::vector<Point> coordinates_;
  std::vector<Score> scores_;
  std::vector<SourceId> source_ids_;
  std::optional<DistanceRule> rule_;                 // coordinate instances
  std::shared_ptr<const DistanceMatrix> matrix_;     // explicit instances, small coordinate ones
  // matrix_'s row-major data (shared by every copy, so valid as long as matrix_), or null.
  const Distance* table_ = nullptr;
  std::size_t table_stride_ = 0;
  int uavs_ = 1;
  Distance flight_range_ = 0.0;
  bool closed_tours_ = true;
  bool unit_scores_ = true;
  Score total_score_ = 0;
  Distance critical_distance_ = 0.0;
};

// Builds an Instance node by node. Nodes are given in final order: start depot, targets, end depot.
// build() throws std::invalid_argument naming the broken invariant.
class InstanceBuilder {
 public:
  InstanceBuilder& name(std::string value);
  InstanceBuilder& source_path(std::string value);
  InstanceBuilder& format(InstanceFormat value);
  // Either coordinates for every node (distances then by a rule: Euclidean unless set with
  // distance_rule, or an explicit matrix if one is given) ...
  InstanceBuilder& add_node(SourceId source_id, Point where, Score score);
  // ... or no coordinates and an explicit distance matrix.
  InstanceBuilder& add_node(SourceId source_id, Score score);
  InstanceBuilder& distances(DistanceMatrix matrix);
  InstanceBuilder& distance_rule(DistanceRule rule);
  InstanceBuilder& fleet(int uavs, Distance flight_range);
  // Set when start and end depot stand at the same place (a closed tour).
  InstanceBuilder& closed_tours(bool value);

  // The rvalue form moves the distance matrix into the instance instead of copying it.
  Instance build() const&;
  Instance build() &&;

 private:
  std::string name_;
  std::string source_path_;
  InstanceFormat format_ = InstanceFormat::generated;
  std::vector<SourceId> source_ids_;
  std::vector<Point> coordinates_;
  std::vector<Score> scores_;
  std::optional<DistanceMatrix> distances_;
  DistanceRule rule_;
  bool with_coordinates_ = true;
  int uavs_ = 1;
  Distance flight_range_ = 0.0;
  std::optional<bool> closed_tours_;

  Instance build_from(std::optional<DistanceMatrix>& distances) const;
};

// The instance with only `targets` (ascending targets of `instance`) between its depots, under
// another name: the same fleet, coordinates and rule, or the same matrix entries, so every distance
// is the same number. Target k of the result is targets[k - 1] of `instance`.
Instance restricted_to_targets(const Instance& instance, const std::vector<NodeIndex>& targets, std::string name);

// Instances are limited by the memory they take, estimated before anything is allocated: an
// explicit matrix takes 8 n² bytes (and its reader holds the weights once more while loading), a
// coordinate instance about kBytesPerCoordinateNode per node while it is read.
inline constexpr double kInstanceMemoryLimitBytes = 4.0 * (1ull << 30);
inline constexpr double kBytesPerCoordinateNode = 256.0;
// A dense matrix handed out by Instance::dense_distances(): 2 GiB, 16 384 nodes.
inline constexpr double kDenseMatrixLimitBytes = 2.0 * (1ull << 30);
// Coordinate instances up to this many nodes keep their matrix too (32 MiB at most): the solvers'
// inner loops then read a table, as before.
inline constexpr std::int64_t kKeptMatrixNodes = 2048;
// Empty when an instance of `nodes` nodes fits the memory limit; otherwise the memory it would need
// and the limit, for an error message.
std::string instance_size_problem(std::int64_t nodes, bool explicit_matrix);
// Coordinates beyond this are refused, so that every distance a rule gives is finite.
inline constexpr double kMaxCoordinate = 1e150;
// Bytes of a dense n x n matrix of distances.
double dense_matrix_bytes(std::int64_t nodes);

// Scores are summed in 64-bit integers and written to JSON, where readers often hold numbers as
// doubles: the total of an instance's scores must stay at most 2^53, where both are exact.
inline constexpr Score kMaxTotalScore = Score{1} << 53;

// Checks a fleet; throws std::invalid_argument("number of UAVs must be ...") etc.
void check_fleet(int uavs, Distance flight_range);

}  // namespace uavcover
