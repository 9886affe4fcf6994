#pragma once
// TSPLIB95 reader (symmetric TSP files): NODE_COORD_SECTION with EUC_2D, CEIL_2D, ATT or GEO, or an
// EXPLICIT EDGE_WEIGHT_SECTION in any of the nine matrix layouts. See docs/formats.md.
#include <optional>
#include <string>
#include <string_view>

#include "instances/loader.h"
#include "models/distance_rule.h"
#include "models/types.h"

namespace uavcover {

enum class TsplibMetric { euc_2d, ceil_2d, att, geo };

// The distance between two nodes under a TSPLIB metric. With `rounded` false, the real-valued
// length (Euclidean for EUC_2D and CEIL_2D, sqrt((dx²+dy²)/10) for ATT, the great-circle formula
// without its final truncation for GEO); with `rounded` true, TSPLIB's integer distance (nint,
// ceil, ATT's +1 rule, GEO's (int)(d + 1.0)). GEO points are (latitude, longitude) in DDD.MM.
Distance tsplib_distance(TsplibMetric metric, Point a, Point b, bool rounded);
// The same as a rule the instance evaluates on demand; the two depots (the base, listed twice) are
// at distance 0.
DistanceRule tsplib_rule(TsplibMetric metric, bool rounded);

// True when the first non-blank line of `content` is a TSPLIB keyword line ("NAME: ...",
// "DIMENSION : 5", "NODE_COORD_SECTION", ...).
bool looks_like_tsplib(std::string_view content);

// Reads TSPLIB text. `file` names the file in errors and becomes the source path; `name` is the
// instance's name. The base is node `base` (default node 1): it becomes the start depot and, as a
// copy with the same source id, the end depot; the other nodes are the targets, in file order, each
// with score 1. Throws InputError(file, line, ...).
ReadInstance read_tsplib(std::string_view content, const std::string& file, const std::string& name,
                         std::optional<SourceId> base, bool tsplib_distances);

}  // namespace uavcover
