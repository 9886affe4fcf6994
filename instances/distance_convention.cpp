#include "instances/distance_convention.h"

#include <cmath>
#include <stdexcept>

namespace uavcover {

std::string to_string(DistanceConvention convention) {
  switch (convention) {
    case DistanceConvention::real: return "real";
    case DistanceConvention::nint: return "nint";
    case DistanceConvention::floor: return "floor";
    case DistanceConvention::ceil: return "ceil";
    case DistanceConvention::tsplib: return "tsplib";
  }
  return "unknown";
}

std::vector<std::string> distance_convention_names() { return {"real", "nint", "floor", "ceil", "tsplib"}; }

DistanceConvention parse_distance_convention(std::string_view text) {
  for (const auto convention : {DistanceConvention::real, DistanceConvention::nint, DistanceConvention::floor,
                                DistanceConvention::ceil, DistanceConvention::tsplib}) {
    if (text == to_string(convention)) return convention;
  }
  throw std::invalid_argument("--distances must be one of real, nint, floor, ceil, tsplib; got '" +
                              std::string(text) + "'");
}

namespace {

DistanceRounding rounding_of(DistanceConvention convention) {
  switch (convention) {
    case DistanceConvention::nint: return DistanceRounding::nint;
    case DistanceConvention::floor: return DistanceRounding::floor;
    case DistanceConvention::ceil: return DistanceRounding::ceil;
    case DistanceConvention::real:
    case DistanceConvention::tsplib: break;
  }
  return DistanceRounding::none;
}

}  // namespace

Distance rounded_distance(Distance real_distance, DistanceConvention convention) {
  return round_distance(real_distance, rounding_of(convention));
}

Instance with_rounded_distances(const Instance& instance, DistanceConvention convention) {
  if (convention == DistanceConvention::real) return instance;
  if (convention == DistanceConvention::tsplib) {
    throw std::invalid_argument("--distances tsplib is applied by the TSPLIB reader, not to a built instance");
  }
  if (!instance.has_coordinates()) {
    throw std::invalid_argument("--distances " + to_string(convention) + " applies to coordinate files only, not to " +
                                (instance.source_path().empty() ? instance.name() : instance.source_path()) +
                                " (an explicit distance matrix is used as given)");
  }
  if (instance.explicit_distances()) {
    throw std::invalid_argument("--distances " + to_string(convention) + " applies to a distance rule on coordinates, "
                                "not to the explicit matrix of " +
                                (instance.source_path().empty() ? instance.name() : instance.source_path()));
  }
  DistanceRule rule = instance.distance_rule();
  // An integer rule (TSPLIB's own) stays as it is: rounding an integer changes nothing.
  if (rule.rounding == DistanceRounding::none) rule.rounding = rounding_of(convention);
  InstanceBuilder builder;
  builder.name(instance.name()).source_path(instance.source_path()).format(instance.format());
  for (NodeIndex node = 0; node < instance.num_nodes(); ++node)
    builder.add_node(instance.source_id(node), instance.coordinates(node), instance.score(node));
  builder.distance_rule(rule).fleet(instance.uavs(), instance.flight_range());
  builder.closed_tours(instance.closed_tours());
  return builder.build();
}

}  // namespace uavcover
