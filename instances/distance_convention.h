#pragma once
// How distances are read from coordinates (--distances): real Euclidean (the default), rounded to
// the nearest integer, down or up, or TSPLIB's own rule for the file's EDGE_WEIGHT_TYPE (the same
// as --tsplib-distances). docs/formats.md describes each one.
#include <string>
#include <string_view>
#include <vector>

#include "models/instance.h"

namespace uavcover {

enum class DistanceConvention {
  real,    // "real": the real-valued distance of the file's metric (default)
  nint,    // "nint": rounded to the nearest integer, floor(d + 0.5) (TSPLIB's nint for EUC_2D)
  floor,   // "floor": rounded down
  ceil,    // "ceil": rounded up
  tsplib,  // "tsplib": TSPLIB's rule for the file's EDGE_WEIGHT_TYPE (TSPLIB files only)
};

std::string to_string(DistanceConvention convention);
// Throws std::invalid_argument naming --distances and its choices.
DistanceConvention parse_distance_convention(std::string_view text);
std::vector<std::string> distance_convention_names();

// `real_distance` rounded as `convention` says (nint, floor or ceil; real returns it unchanged).
Distance rounded_distance(Distance real_distance, DistanceConvention convention);

// The same instance with every distance rounded by `convention` (nint, floor or ceil); the critical
// distance and the closed-tour test follow the rounded rule. Throws std::invalid_argument when
// the instance has no coordinates (an explicit matrix is taken as given) or for tsplib, which only
// the TSPLIB reader can apply.
Instance with_rounded_distances(const Instance& instance, DistanceConvention convention);

}  // namespace uavcover
