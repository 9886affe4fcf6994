#include "models/distance_rule.h"

#include <algorithm>
#include <cmath>

namespace uavcover {

namespace {

// TSPLIB's GEO conversion of DDD.MM (degrees.minutes) to radians, with TSPLIB's value of pi. The
// degrees are truncated, as in the reference implementations whose tour lengths match the
// published optima.
double geo_radians(double ddd_mm) {
  constexpr double kTsplibPi = 3.141592;
  const double degrees = std::trunc(ddd_mm);
  const double minutes = ddd_mm - degrees;
  return kTsplibPi * (degrees + 5.0 * minutes / 3.0) / 180.0;
}

}  // namespace

Distance metric_distance(CoordinateMetric metric, Point a, Point b) {
  const double dx = a.x - b.x;
  const double dy = a.y - b.y;
  switch (metric) {
    case CoordinateMetric::euclidean: return std::hypot(dx, dy);
    case CoordinateMetric::att: return std::sqrt((dx * dx + dy * dy) / 10.0);
    case CoordinateMetric::geo: {
      constexpr double kEarthRadius = 6378.388;
      const double latitude_a = geo_radians(a.x), longitude_a = geo_radians(a.y);
      const double latitude_b = geo_radians(b.x), longitude_b = geo_radians(b.y);
      const double q1 = std::cos(longitude_a - longitude_b);
      const double q2 = std::cos(latitude_a - latitude_b);
      const double q3 = std::cos(latitude_a + latitude_b);
      // Rounding can push the cosine a hair outside [-1, 1], where acos is NaN.
      const double cosine = std::clamp(0.5 * ((1.0 + q1) * q2 - (1.0 - q1) * q3), -1.0, 1.0);
      return kEarthRadius * std::acos(cosine);
    }
  }
  return 0.0;
}

Distance round_distance(Distance real, DistanceRounding rounding) {
  switch (rounding) {
    case DistanceRounding::none: return real;
    case DistanceRounding::nint: return std::floor(real + 0.5);
    case DistanceRounding::floor: return std::floor(real);
    case DistanceRounding::ceil: return std::ceil(real);
    case DistanceRounding::att_up: {
      const double t = std::floor(real + 0.5);
      return t < real ? t + 1.0 : t;
    }
    case DistanceRounding::geo_truncate: return std::floor(real + 1.0);
  }
  return real;
}

Distance DistanceRule::between(Point a, Point b) const {
  return round_distance(metric_distance(metric, a, b), rounding);
}

}  // namespace uavcover
