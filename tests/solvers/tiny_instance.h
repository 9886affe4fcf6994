#pragma once
// Tiny instances described point by point, shared by the exact solvers' tests.
#include <algorithm>
#include <cmath>
#include <vector>

#include "models/instance.h"
#include "models/random.h"

namespace uavcover::testing {

struct TinySpec {
  std::vector<Point> targets;
  std::vector<Score> scores;
  Point start{0.0, 0.0};
  Point end{0.0, 0.0};
  bool closed = true;
  int uavs = 1;
  Distance range = 1.0;
};

// Start depot id 0, targets 1..n in order, end depot n + 1.
inline Instance make_instance(const TinySpec& spec) {
  InstanceBuilder builder;
  builder.name("test").add_node(0, spec.start, 0);
  for (std::size_t i = 0; i < spec.targets.size(); ++i) {
    builder.add_node(static_cast<SourceId>(i + 1), spec.targets[i], spec.scores[i]);
  }
  builder.add_node(static_cast<SourceId>(spec.targets.size() + 1), spec.end, 0);
  return builder.closed_tours(spec.closed).fleet(spec.uavs, spec.range).build();
}

// Depots and targets drawn in [0,10]²: a closed tour or distinct depots, unit scores or scores
// from `draw_score` (one coin each). Fleet and range are left to the caller.
template <class DrawScore>
TinySpec random_layout(Rng& rng, int targets, DrawScore draw_score) {
  TinySpec spec;
  spec.closed = rng.below(2) == 0;
  spec.start = {rng.uniform() * 10.0, rng.uniform() * 10.0};
  spec.end = spec.closed ? spec.start : Point{rng.uniform() * 10.0, rng.uniform() * 10.0};
  const bool unit = rng.below(2) == 0;
  for (int i = 0; i < targets; ++i) {
    spec.targets.push_back({rng.uniform() * 10.0, rng.uniform() * 10.0});
    spec.scores.push_back(unit ? 1 : draw_score());
  }
  return spec;
}

// Tiny instances of every kind: 1-4 UAVs, unit or Chao-like integer scores, closed tours or
// distinct depots, ranges from "few targets reachable" to "nearly all".
inline TinySpec random_spec(Rng& rng, int targets) {
  TinySpec spec = random_layout(rng, targets, [&rng] { return static_cast<Score>(5 * (1 + rng.below(4))); });
  spec.uavs = 1 + static_cast<int>(rng.below(4));
  Distance critical = 0.0;
  for (const Point& p : spec.targets) {
    critical = std::max(critical, std::hypot(p.x - spec.start.x, p.y - spec.start.y) +
                                      std::hypot(p.x - spec.end.x, p.y - spec.end.y));
  }
  const double factors[] = {0.5, 0.75, 1.0, 1.5};
  spec.range = std::max(critical, 1.0) * factors[rng.below(4)];
  return spec;
}

// Target 2 is 10 from the base but 1 from targets 1 and 3, which are 1 from the base: its own round
// trip is 20, yet 0 -> 1 -> 2 -> 3 -> 0 is 4. A matrix that breaks the triangle inequality.
inline Instance shortcut_instance(int uavs, Distance range) {
  InstanceBuilder builder;
  builder.name("shortcut").add_node(0, 0).add_node(1, 1).add_node(2, 1).add_node(3, 1).add_node(4, 0);
  DistanceMatrix d(5, 5);
  d << 0, 1, 10, 1, 0,  //
      1, 0, 1, 6, 1,    //
      10, 1, 0, 1, 10,  //
      1, 6, 1, 0, 1,    //
      0, 1, 10, 1, 0;
  return builder.distances(d).closed_tours(true).fleet(uavs, range).build();
}

}  // namespace uavcover::testing
