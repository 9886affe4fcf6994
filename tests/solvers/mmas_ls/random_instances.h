#pragma once
// Small random TOP instances for the property tests: random points and integer scores, open or
// closed tours, a few UAVs and a flight range around the critical distance; or unit scores on
// random points or an asymmetric matrix, for the sweeps that only shorten routes.
#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "models/instance.h"
#include "models/random.h"

namespace uavcover::testing {

inline Instance random_instance(Rng& rng, int targets, int uavs, double range_factor, bool closed) {
  InstanceBuilder builder;
  builder.name("random");
  const Point start{rng.uniform() * 100.0, rng.uniform() * 100.0};
  builder.add_node(0, start, 0);
  for (int t = 1; t <= targets; ++t) {
    builder.add_node(t, Point{rng.uniform() * 100.0, rng.uniform() * 100.0},
                     static_cast<Score>(1 + rng.below(10)));
  }
  const Point end = closed ? start : Point{rng.uniform() * 100.0, rng.uniform() * 100.0};
  builder.add_node(targets + 1, end, 0);
  builder.fleet(uavs, 1.0);
  const Instance draft = builder.build();
  return draft.with_fleet(uavs, std::max(1.0, range_factor * draft.critical_distance()));
}

// Unit scores on random points; with `asymmetric` the same distances as an explicit matrix, each
// entry stretched by up to 30 % on its own, so that d(i, j) != d(j, i). One UAV and a range that
// any order fits unless told otherwise.
inline Instance random_unit_score_instance(Rng& rng, int targets, bool closed, bool asymmetric, int uavs = 1,
                                           double range = 1e9) {
  InstanceBuilder builder;
  builder.name("shortening");
  std::vector<Point> points;
  points.push_back(Point{rng.uniform() * 100.0, rng.uniform() * 100.0});
  for (int t = 1; t <= targets; ++t) points.push_back(Point{rng.uniform() * 100.0, rng.uniform() * 100.0});
  points.push_back(closed ? points.front() : Point{rng.uniform() * 100.0, rng.uniform() * 100.0});
  const int nodes = static_cast<int>(points.size());
  for (int k = 0; k < nodes; ++k) {
    const Score score = k == 0 || k == nodes - 1 ? 0 : 1;
    if (asymmetric) {
      builder.add_node(k, score);
    } else {
      builder.add_node(k, points[static_cast<std::size_t>(k)], score);
    }
  }
  if (asymmetric) {
    DistanceMatrix matrix(nodes, nodes);
    for (int i = 0; i < nodes; ++i) {
      for (int j = 0; j < nodes; ++j) {
        const Point& a = points[static_cast<std::size_t>(i)];
        const Point& b = points[static_cast<std::size_t>(j)];
        matrix(i, j) = i == j ? 0.0 : std::hypot(a.x - b.x, a.y - b.y) * (1.0 + 0.3 * rng.uniform());
      }
    }
    builder.distances(std::move(matrix));
  }
  builder.closed_tours(closed);
  builder.fleet(uavs, range);
  return builder.build();
}

}  // namespace uavcover::testing
