#pragma once
// How a coordinate instance's distances follow from its coordinates: a metric on the plane (or on
// TSPLIB's sphere), then an optional rounding of that real value. Evaluated on demand, so a large
// instance needs no n x n matrix; the formulas are the ones the readers used to fill the matrix
// with, so every distance is the same double as before.
#include "models/types.h"

namespace uavcover {

enum class CoordinateMetric {
  euclidean,  // hypot(dx, dy): EUC_2D, CEIL_2D, Chao files, generated instances
  att,        // TSPLIB ATT's pseudo-Euclidean sqrt((dx² + dy²) / 10)
  geo,        // TSPLIB GEO's great-circle length on points (latitude, longitude) in DDD.MM
};

enum class DistanceRounding {
  none,
  nint,           // floor(d + 0.5): TSPLIB's nint (EUC_2D), --distances nint
  floor,          // --distances floor
  ceil,           // CEIL_2D, --distances ceil
  att_up,         // ATT: nint, then + 1 when that fell below the real value
  geo_truncate,   // GEO: (int)(d + 1.0)
};

struct DistanceRule {
  CoordinateMetric metric = CoordinateMetric::euclidean;
  DistanceRounding rounding = DistanceRounding::none;
  // TSPLIB lists the base once; the end depot is the same node, at distance 0 from the start depot
  // even under a rounding that would give 1 (GEO).
  bool zero_between_depots = false;

  // The distance between two points under the metric and the rounding (no depot rule: the instance
  // applies that, knowing which nodes are the depots).
  Distance between(Point a, Point b) const;
};

// The real-valued length under `metric` (no rounding).
Distance metric_distance(CoordinateMetric metric, Point a, Point b);
// `real` rounded as `rounding` says.
Distance round_distance(Distance real, DistanceRounding rounding);

}  // namespace uavcover
