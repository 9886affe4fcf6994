// The MIP's entry check (issue 14): its memory is estimated from the instance before anything is
// built, and an instance beyond the limit is refused in one line with what to use instead.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "instances/loader.h"
#include "models/instance.h"
#include "solvers/mip/mip_memory.h"
#include "solvers/mip/top_formulation.h"
#include "solvers/registry.h"
#include "solvers/working_memory.h"

namespace uavcover {
namespace {

Instance generated(int targets, int uavs, const std::string& range) {
  LoadOptions options;
  options.uavs = uavs;
  options.range = range;
  return load_instance("gen:uniform:" + std::to_string(targets) + ":1", options);
}

// Arcs between reachable targets whose tour start -> i -> j -> end fits, counted over all pairs.
double all_pair_arcs(const Instance& instance) {
  const auto reachable = instance.reachable_targets();
  double arcs = 2.0 * static_cast<double>(reachable.size());
  for (const NodeIndex a : reachable) {
    for (const NodeIndex b : reachable) {
      if (a != b && fits_range(instance.distance(0, a) + instance.distance(a, b) + instance.distance(b, instance.end_depot()),
                               instance.flight_range()))
        arcs += 1.0;
    }
  }
  return arcs;
}

TEST(MipMemory, CountsTheFormulationsArcsOnSmallInstances) {
  // Up to 2 000 reachable targets every pair is looked at: the formulation's own arc count (it
  // filters on shortest paths, the same as distances on a Euclidean instance).
  const Instance instance = generated(300, 3, "CD/2");
  const mip::MipMemoryEstimate estimate = mip::estimate_mip_memory(instance);
  const mip::TopFormulation formulation = mip::build_formulation(instance);
  EXPECT_EQ(estimate.reachable_targets, formulation.num_targets());
  EXPECT_NEAR(estimate.arcs, static_cast<double>(formulation.arcs.size()), 0.001 * estimate.arcs);
  EXPECT_GT(estimate.bytes, estimate.arcs * mip::kMipBytesPerArc);
  EXPECT_NO_THROW(mip::check_mip_memory(instance));
}

TEST(MipMemory, SamplesPairsAboveTwoThousandReachableTargets) {
  const Instance instance = generated(3000, 3, "CD");
  const mip::MipMemoryEstimate estimate = mip::estimate_mip_memory(instance);
  ASSERT_GT(estimate.reachable_targets, 2000);
  const double exact = all_pair_arcs(instance);
  EXPECT_NEAR(estimate.arcs, exact, 0.02 * exact);
}

TEST(MipMemory, RefusesBeyondTheLimitInOneLineBeforeBuilding) {
  const Instance instance = generated(20000, 10, "0.9CD");
  const mip::MipMemoryEstimate estimate = mip::estimate_mip_memory(instance);
  EXPECT_GT(estimate.bytes, kWorkingMemoryLimitBytes);
  SolverOptions options;
  auto solver = make_solver("mip", options);
  SolveContext context;
  try {
    (void)solver->solve(instance, context);
    FAIL() << "20 000 targets were not refused";
  } catch (const std::invalid_argument& error) {
    const std::string text = error.what();
    EXPECT_EQ(text.find('\n'), std::string::npos) << text;
    EXPECT_NE(text.find("mip would build about"), std::string::npos) << text;
    EXPECT_NE(text.find("4 GiB limit"), std::string::npos) << text;
    EXPECT_NE(text.find("--subsample"), std::string::npos) << text;
    EXPECT_NE(text.find("'gen:uniform:20000:1'"), std::string::npos) << text;
  }
}

}  // namespace
}  // namespace uavcover
