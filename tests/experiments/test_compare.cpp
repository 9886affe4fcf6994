#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "experiments/compare.h"
#include "tests/temp_folder.h"
#include "tests/benchmark_data.h"

namespace uavcover {
namespace {

using testing::TempFolder;

CompareOptions tiny_comparison() {
  CompareOptions options;
  options.instance = "ch150";
  options.load.uavs = 2;
  options.load.range = "CD";
  options.load.subsample = 8;
  options.samples = 5;
  options.solvers = {"nn", "exact-dp"};
  return options;
}

// Every CSV column but time_s (the 8th).
std::string without_times(const std::string& csv) {
  std::string result;
  std::istringstream lines(csv);
  for (std::string line; std::getline(lines, line);) {
    std::istringstream cells(line);
    int column = 0;
    for (std::string cell; std::getline(cells, cell, ',');) {
      if (++column != 8) result += cell + ",";
    }
    result += "\n";
  }
  return result;
}

// A shard's samples as merge-compare reads them: through its CSV file.
std::vector<CompareSample> through_csv(const CompareReport& report, const TempFolder& dir, const std::string& name) {
  const auto path = dir.path() / name;
  std::ofstream(path) << compare_csv(report);
  return read_compare_csv(path);
}

TEST(CompareShards, ShardsMergeIntoTheWholeComparison) {
  UAVCOVER_NEED_INSTANCE("ch150");
  CompareOptions options = tiny_comparison();
  const CompareReport whole = run_compare(options);
  ASSERT_EQ(whole.samples.size(), 5U);

  TempFolder dir;
  std::vector<std::vector<CompareSample>> shards;
  for (int i = 1; i <= 2; ++i) {
    options.shard = {i, 2};
    const CompareReport part = run_compare(options);
    ASSERT_EQ(part.samples.size(), i == 1 ? 3U : 2U);  // seeds 1, 3, 5 and 2, 4
    EXPECT_EQ(part.samples.front().subsample_seed, static_cast<Seed>(i));
    shards.push_back(through_csv(part, dir, "shard" + std::to_string(i) + ".csv"));
  }
  const CompareReport merged = merge_compare_samples(shards, 5);
  EXPECT_EQ(without_times(compare_csv(merged)), without_times(compare_csv(whole)));
  ASSERT_EQ(merged.summaries.size(), 2U);
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(merged.summaries[k].solver, whole.summaries[k].solver);
    EXPECT_EQ(merged.summaries[k].reached_optimum, whole.summaries[k].reached_optimum);
    EXPECT_EQ(merged.summaries[k].with_optimum, whole.summaries[k].with_optimum);
    EXPECT_DOUBLE_EQ(merged.summaries[k].mean_gap, whole.summaries[k].mean_gap);
    EXPECT_DOUBLE_EQ(merged.summaries[k].worst_gap, whole.summaries[k].worst_gap);
  }
  EXPECT_EQ(merged.summaries[1].with_optimum, 5);  // exact-dp proves every sample

  // A missing shard and a shard given twice are refused, naming the samples.
  try {
    merge_compare_samples({shards[0]}, 5);
    ADD_FAILURE() << "a missing shard was merged";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("sample 2 is missing: no shard holds it; sample 4 is missing"),
              std::string::npos)
        << e.what();
  }
  try {
    merge_compare_samples({shards[0], shards[1], shards[1]}, 5);
    ADD_FAILURE() << "a shard given twice was merged";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("sample 2 is held by more than one shard"), std::string::npos) << e.what();
  }
  EXPECT_THROW(merge_compare_samples(shards, 4), std::invalid_argument);  // sample 5 is outside 1..4
}

}  // namespace
}  // namespace uavcover
