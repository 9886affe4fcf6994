#pragma once
// Which targets a route could visit, on any distance matrix the readers accept. A route's prefix
// up to target i is a path from the start depot and its suffix a path to the end depot, so the
// route is at least sp(start, i) + sp(i, end) long. The round trip d(start, i) + d(i, end) is not
// a lower bound when the matrix breaks the triangle inequality (a route through other targets may
// reach i on a shorter way), so bounds and the fleet cap use shortest paths.
#include <optional>
#include <vector>

#include "models/instance.h"
#include "models/types.h"
#include "solvers/deadline.h"

namespace uavcover {

// Shortest path lengths from `source` to every node (or from every node to `source` when
// `reverse`), over the full matrix: dense Dijkstra, O(n²). Empty when `deadline` (if given) expires
// first.
std::vector<Distance> shortest_paths_from(const Instance& instance, NodeIndex source, bool reverse,
                                          const Deadline* deadline = nullptr);

// True when the instance's rule keeps the triangle inequality, so that no path is shorter than the
// direct leg: a plane metric (Euclidean, ATT) unrounded or rounded up (ceil(a) + ceil(b) is an
// integer at least a + b >= c, so at least ceil(c)). Nearest-integer and floor roundings, GEO and
// explicit matrices may break it.
bool keeps_triangle_inequality(const Instance& instance);

// The targets some route within range could visit: a superset of Instance::reachable_targets(),
// equal to it on metric instances. O(n) when every round trip fits or the rule keeps the triangle
// inequality; otherwise two dense Dijkstras, O(n²).
std::vector<NodeIndex> routable_targets(const Instance& instance);

// The total score of the routable targets: an upper bound on every solution's score.
Score routable_score(const Instance& instance);
// The same, or nullopt when the shortest paths it needs are not done by `deadline`.
std::optional<Score> routable_score(const Instance& instance, const Deadline& deadline);

// The fleet the solvers need: no solution uses more non-empty routes than there are routable
// targets (at least 1), so a larger fleet is capped at that count.
int useful_fleet(const Instance& instance);

}  // namespace uavcover
