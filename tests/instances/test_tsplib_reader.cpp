#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "fixtures.h"
#include "instances/loader.h"
#include "instances/tsplib_reader.h"

namespace uavcover {
namespace {

using testing::fixture;

std::vector<SourceId> source_ids(const Instance& instance) {
  std::vector<SourceId> ids;
  for (NodeIndex node = 0; node < instance.num_nodes(); ++node) ids.push_back(instance.source_id(node));
  return ids;
}

// Distance between the nodes with these TSPLIB ids (the base as the start depot).
Distance between(const Instance& instance, SourceId from, SourceId to) {
  const auto node = [&](SourceId id) {
    return id == instance.source_id(Instance::start_depot()) ? Instance::start_depot()
                                                             : instance.target_with_source_id(id).value();
  };
  return instance.distance(node(from), node(to));
}

Instance read(const std::string& relative, bool tsplib_distances = false, std::optional<SourceId> base = {}) {
  LoadOptions options;
  options.tsplib_distances = tsplib_distances;
  options.base = base;
  return read_instance_file(fixture(relative), options).instance;
}

TEST(TsplibReader, Euc2dRealDistancesAndLayout) {
  const Instance instance = read("tsplib/euc_tiny.tsp");
  EXPECT_EQ(instance.name(), "euc_tiny");
  EXPECT_EQ(instance.format(), InstanceFormat::tsplib);
  EXPECT_EQ(instance.num_targets(), 3);
  EXPECT_EQ(source_ids(instance), (std::vector<SourceId>{1, 2, 3, 4, 1}));
  EXPECT_TRUE(instance.closed_tours());
  EXPECT_TRUE(instance.unit_scores());
  EXPECT_EQ(instance.score(Instance::start_depot()), 0);
  EXPECT_EQ(instance.score(instance.end_depot()), 0);
  EXPECT_EQ(instance.distance(Instance::start_depot(), instance.end_depot()), 0.0);
  ASSERT_TRUE(instance.has_coordinates());
  EXPECT_DOUBLE_EQ(instance.coordinates(3).x, 1.0);  // "1.0e0 1e+00"
  EXPECT_DOUBLE_EQ(instance.coordinates(3).y, 1.0);

  EXPECT_DOUBLE_EQ(between(instance, 1, 2), 5.0);
  EXPECT_DOUBLE_EQ(between(instance, 1, 3), 2.5);
  EXPECT_DOUBLE_EQ(between(instance, 1, 4), std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(between(instance, 2, 3), 2.5);
  EXPECT_DOUBLE_EQ(between(instance, 2, 4), std::sqrt(13.0));
  EXPECT_DOUBLE_EQ(between(instance, 4, 3), std::sqrt(1.25));
  EXPECT_EQ(instance.dense_distances(), instance.dense_distances().transpose());

  // CD = the round trip to the farthest target, node 2 at distance 5.
  EXPECT_DOUBLE_EQ(instance.critical_distance(), 10.0);
  // The reader's provisional fleet: one UAV with range max(CD, 1).
  EXPECT_EQ(instance.uavs(), 1);
  EXPECT_DOUBLE_EQ(instance.flight_range(), 10.0);
}

TEST(TsplibReader, Euc2dTsplibRounding) {
  const Instance instance = read("tsplib/euc_tiny.tsp", true);
  EXPECT_EQ(between(instance, 1, 2), 5.0);
  EXPECT_EQ(between(instance, 1, 3), 3.0);  // nint(2.5) rounds half up
  EXPECT_EQ(between(instance, 1, 4), 1.0);  // nint(1.414)
  EXPECT_EQ(between(instance, 2, 4), 4.0);  // nint(3.606)
  EXPECT_EQ(between(instance, 4, 3), 1.0);  // nint(1.118)
  EXPECT_EQ(instance.distance(Instance::start_depot(), instance.end_depot()), 0.0);
}

TEST(TsplibReader, BaseOptionPicksTheDepot) {
  const Instance instance = read("tsplib/euc_tiny.tsp", false, 3);
  EXPECT_EQ(source_ids(instance), (std::vector<SourceId>{3, 1, 2, 4, 3}));
  EXPECT_DOUBLE_EQ(instance.distance(Instance::start_depot(), 1), 2.5);  // base 3 to node 1
  EXPECT_DOUBLE_EQ(instance.distance(3, instance.end_depot()), std::sqrt(1.25));
  EXPECT_DOUBLE_EQ(instance.critical_distance(), 5.0);
}

TEST(TsplibReader, Ceil2dWithoutEof) {
  const Instance real = read("tsplib/ceil_tiny.tsp");
  EXPECT_EQ(real.num_targets(), 2);
  EXPECT_DOUBLE_EQ(between(real, 1, 2), std::sqrt(2.0));  // real Euclidean unless asked
  EXPECT_DOUBLE_EQ(between(real, 1, 3), 5.0);
  EXPECT_DOUBLE_EQ(between(real, 2, 3), std::sqrt(13.0));
  const Instance rounded = read("tsplib/ceil_tiny.tsp", true);
  EXPECT_EQ(between(rounded, 1, 2), 2.0);
  EXPECT_EQ(between(rounded, 1, 3), 5.0);
  EXPECT_EQ(between(rounded, 2, 3), 4.0);
}

TEST(TsplibReader, AttPseudoEuclideanWithCrlf) {
  const Instance real = read("tsplib/att_tiny.tsp");
  EXPECT_DOUBLE_EQ(between(real, 1, 2), std::sqrt(10.0));
  EXPECT_DOUBLE_EQ(between(real, 1, 3), 10.0);
  EXPECT_DOUBLE_EQ(between(real, 2, 3), std::sqrt(50.0));
  const Instance rounded = read("tsplib/att_tiny.tsp", true);
  EXPECT_EQ(between(rounded, 1, 2), 4.0);   // nint(3.16) = 3 < 3.16, so 3 + 1
  EXPECT_EQ(between(rounded, 1, 3), 10.0);  // exactly 10: no +1
  EXPECT_EQ(between(rounded, 2, 3), 8.0);   // nint(7.07) = 7 < 7.07, so 7 + 1
}

TEST(TsplibReader, GeoUsesDegreesAndMinutes) {
  constexpr double kRadius = 6378.388;
  constexpr double kPi = 3.141592;  // TSPLIB's
  const double one_degree = kPi / 180.0;
  const Instance real = read("tsplib/geo_tiny.tsp");
  EXPECT_EQ(real.num_targets(), 3);
  // Along the equator, 1 degree of longitude.
  EXPECT_NEAR(between(real, 1, 2), kRadius * one_degree, 1e-9);
  // "0.30" is 30 minutes = half a degree of latitude, not 0.3 degrees.
  EXPECT_NEAR(between(real, 1, 3), kRadius * 0.5 * one_degree, 1e-9);
  EXPECT_NEAR(between(real, 3, 4), kRadius * one_degree, 1e-9);  // from -0.30 to 0.30
  // Right spherical triangle (Napier): cos c = cos(0.5 deg) cos(1 deg).
  EXPECT_NEAR(between(real, 2, 3), kRadius * std::acos(std::cos(0.5 * one_degree) * std::cos(one_degree)), 1e-6);

  const Instance rounded = read("tsplib/geo_tiny.tsp", true);
  EXPECT_EQ(between(rounded, 1, 2), 112.0);  // (int)(111.32 + 1.0)
  EXPECT_EQ(between(rounded, 1, 3), 56.0);   // (int)(55.66 + 1.0)
  EXPECT_EQ(rounded.distance(Instance::start_depot(), rounded.end_depot()), 0.0);
}

TEST(TsplibReader, EveryExplicitLayoutGivesTheSameInstance) {
  const DistanceMatrix expected = (DistanceMatrix(5, 5) << 0, 3, 5, 7, 0,  //
                                   3, 0, 4, 6, 3,                          //
                                   5, 4, 0, 2, 5,                          //
                                   7, 6, 2, 0, 7,                          //
                                   0, 3, 5, 7, 0)
                                      .finished();
  for (const char* layout : {"full_matrix", "upper_row", "lower_row", "upper_diag_row", "lower_diag_row",
                             "upper_col", "lower_diag_col"}) {
    SCOPED_TRACE(layout);
    const Instance instance = read(std::string("tsplib/explicit_") + layout + ".tsp");
    EXPECT_FALSE(instance.has_coordinates());
    EXPECT_EQ(source_ids(instance), (std::vector<SourceId>{1, 2, 3, 4, 1}));
    EXPECT_EQ(instance.dense_distances(), expected);
    EXPECT_DOUBLE_EQ(instance.critical_distance(), 14.0);
    // tsplib_distances changes nothing for given weights.
    EXPECT_EQ(read(std::string("tsplib/explicit_") + layout + ".tsp", true).dense_distances(), expected);
  }
}

TEST(TsplibReader, ExplicitWithAnotherBase) {
  const Instance instance = read("tsplib/explicit_upper_row.tsp", false, 2);
  EXPECT_EQ(source_ids(instance), (std::vector<SourceId>{2, 1, 3, 4, 2}));
  EXPECT_EQ(instance.distance(0, 1), 3.0);  // node 2 to node 1
  EXPECT_EQ(instance.distance(0, 3), 6.0);  // node 2 to node 4
  EXPECT_EQ(instance.distance(2, 3), 2.0);  // node 3 to node 4
  EXPECT_EQ(instance.distance(0, 4), 0.0);
}

TEST(TsplibReader, AcceptsByteOrderMarkOddSpacingAndUnsortedIds) {
  const testing::TemporaryFolder folder("tsplib-quirks");
  const auto path = folder.write("quirks.tsp",
                                 "\xEF\xBB\xBFname : quirks\n  DIMENSION:2 \nEDGE_WEIGHT_TYPE:\tEUC_2D\n\n"
                                 "NODE_COORD_SECTION\n\n 2\t+3.0 4E0\n1 0 0\nEOF\nnot read after EOF\n");
  const Instance instance = read_instance_file(path, {}).instance;
  EXPECT_EQ(instance.name(), "quirks");
  EXPECT_EQ(source_ids(instance), (std::vector<SourceId>{1, 2, 1}));
  EXPECT_DOUBLE_EQ(instance.distance(0, 1), 5.0);
}

TEST(TsplibReader, DistanceFunctionMatchesHandValues) {
  EXPECT_DOUBLE_EQ(tsplib_distance(TsplibMetric::euc_2d, {0, 0}, {3, 4}, false), 5.0);
  EXPECT_EQ(tsplib_distance(TsplibMetric::euc_2d, {0, 0}, {0.5, 0}, true), 1.0);
  EXPECT_EQ(tsplib_distance(TsplibMetric::euc_2d, {0, 0}, {0.49, 0}, true), 0.0);
  EXPECT_EQ(tsplib_distance(TsplibMetric::ceil_2d, {0, 0}, {3, 4.01}, true), 6.0);
  EXPECT_EQ(tsplib_distance(TsplibMetric::att, {0, 0}, {30, 10}, true), 10.0);
  EXPECT_EQ(tsplib_distance(TsplibMetric::att, {0, 0}, {31, 10}, true), 11.0);
  EXPECT_EQ(tsplib_distance(TsplibMetric::geo, {12.30, 45.15}, {12.30, 45.15}, false), 0.0);
  // 0.50 is 0 degrees 50 minutes: the degrees are truncated, not rounded to 1.
  EXPECT_NEAR(tsplib_distance(TsplibMetric::geo, {0, 0}, {0.50, 0}, false),
              6378.388 * 3.141592 * (50.0 / 60.0) / 180.0, 1e-9);
}

TEST(TsplibReader, FormatDetection) {
  EXPECT_TRUE(looks_like_tsplib("NAME: x\n"));
  EXPECT_TRUE(looks_like_tsplib("\n  DIMENSION : 5\n"));
  EXPECT_TRUE(looks_like_tsplib("type:TSP"));
  EXPECT_FALSE(looks_like_tsplib("n 5\nm 2\n"));
  EXPECT_FALSE(looks_like_tsplib("FOO: bar\n"));
  EXPECT_FALSE(looks_like_tsplib(""));
}

}  // namespace
}  // namespace uavcover
