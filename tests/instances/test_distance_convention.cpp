#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "fixtures.h"
#include "instances/distance_convention.h"
#include "instances/loader.h"

namespace uavcover {
namespace {

using testing::fixture;

Instance read(const std::string& relative, DistanceConvention distances, bool tsplib_distances = false) {
  LoadOptions options;
  options.distances = distances;
  options.tsplib_distances = tsplib_distances;
  return read_instance_file(fixture(relative), options).instance;
}

// euc_tiny.tsp: base (0,0), then (3,4), (1.5,2), (1,1); the targets are nodes 1..3.
TEST(DistanceConvention, RoundsEveryRealDistanceAndTheCriticalDistanceFollows) {
  const Instance real = read("tsplib/euc_tiny.tsp", DistanceConvention::real);
  ASSERT_DOUBLE_EQ(real.distance(0, 2), 2.5);
  ASSERT_NEAR(real.distance(1, 3), std::sqrt(13.0), 1e-12);
  struct Expected {
    DistanceConvention convention;
    double half;      // 2.5
    double root13;    // 3.606
    double root2;     // 1.414
  };
  for (const Expected e : {Expected{DistanceConvention::nint, 3, 4, 1}, Expected{DistanceConvention::floor, 2, 3, 1},
                           Expected{DistanceConvention::ceil, 3, 4, 2}}) {
    const Instance rounded = read("tsplib/euc_tiny.tsp", e.convention);
    EXPECT_EQ(rounded.distance(0, 2), e.half) << to_string(e.convention);
    EXPECT_EQ(rounded.distance(1, 3), e.root13) << to_string(e.convention);
    EXPECT_EQ(rounded.distance(0, 3), e.root2) << to_string(e.convention);
    EXPECT_EQ(rounded.distance(0, 1), 5.0);  // integers stay
    EXPECT_EQ(rounded.critical_distance(), 10.0);
    EXPECT_TRUE(rounded.closed_tours());
    EXPECT_EQ(rounded.num_targets(), real.num_targets());
    EXPECT_EQ(rounded.name(), real.name());
  }
}

TEST(DistanceConvention, NintIsTsplibsOwnRuleForEuc2dAndTsplibIsTheOldFlag) {
  const Instance nint = read("tsplib/euc_tiny.tsp", DistanceConvention::nint);
  const Instance tsplib = read("tsplib/euc_tiny.tsp", DistanceConvention::tsplib);
  const Instance old_flag = read("tsplib/euc_tiny.tsp", DistanceConvention::real, true);
  EXPECT_EQ(nint.dense_distances(), tsplib.dense_distances());
  EXPECT_EQ(tsplib.dense_distances(), old_flag.dense_distances());
  // CEIL_2D's own rule is the ceiling, not nint.
  EXPECT_EQ(read("tsplib/ceil_tiny.tsp", DistanceConvention::tsplib).dense_distances(),
            read("tsplib/ceil_tiny.tsp", DistanceConvention::ceil).dense_distances());
}

TEST(DistanceConvention, ChaoFilesRoundTooButTsplibRulesAndMatricesAreRefused) {
  const Instance real = read("chao/tiny_closed.txt", DistanceConvention::real);
  const Instance floored = read("chao/tiny_closed.txt", DistanceConvention::floor);
  for (NodeIndex i = 0; i < real.num_nodes(); ++i) {
    for (NodeIndex j = 0; j < real.num_nodes(); ++j) EXPECT_EQ(floored.distance(i, j), std::floor(real.distance(i, j)));
  }
  EXPECT_THROW(read("chao/tiny_closed.txt", DistanceConvention::tsplib), std::invalid_argument);
  try {
    read("tsplib/explicit_full_matrix.tsp", DistanceConvention::floor);
    ADD_FAILURE() << "rounded an explicit matrix";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("coordinate files only"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("explicit_full_matrix.tsp"), std::string::npos) << error.what();
  }
  EXPECT_THROW(read("tsplib/euc_tiny.tsp", DistanceConvention::floor, true), std::invalid_argument);
}

TEST(DistanceConvention, NamesRoundTripAndUnknownNamesAreRejected) {
  for (const auto& name : distance_convention_names()) EXPECT_EQ(to_string(parse_distance_convention(name)), name);
  try {
    parse_distance_convention("round");
    ADD_FAILURE() << "accepted 'round'";
  } catch (const std::invalid_argument& error) {
    EXPECT_EQ(std::string(error.what()), "--distances must be one of real, nint, floor, ceil, tsplib; got 'round'");
  }
}

}  // namespace
}  // namespace uavcover
