// Input that is not merely malformed but hostile: files that are not regular files, that would
// make the readers allocate without bound, or whose numbers overflow what the model holds.
// (Issue 18, items 9, 13, 15 and 16.)
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "fixtures.h"
#include "instances/input_file.h"
#include "instances/loader.h"
#include "instances/tsplib_reader.h"

namespace uavcover {
namespace {

using testing::fixture;
using testing::TemporaryFolder;

// The InputError reading `path` raises; fails the test when it raises none.
InputError read_error(const std::string& path) {
  try {
    read_instance_file(path, {});
  } catch (const InputError& error) {
    return error;
  }
  ADD_FAILURE() << path << " was read without an error";
  return InputError("", 0, "");
}

bool mentions(const InputError& error, const std::string& text) {
  return std::string(error.what()).find(text) != std::string::npos;
}

std::string read_fixture(const std::string& relative) {
  return read_input_file(fixture(relative), "fixture", "fixture");
}

TEST(HostileInstanceFile, FifoIsRefusedWithoutBlocking) {
  const TemporaryFolder folder("fifo");
  const std::string fifo = (folder.path() / "instance.tsp").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const InputError error = read_error(fifo);
  EXPECT_EQ(error.file(), fifo);
  EXPECT_TRUE(mentions(error, "is a FIFO")) << error.what();
  // Through the loader too: a FIFO given as the instance is not reported as missing.
  try {
    LoadOptions options;
    options.uavs = 1;
    options.range = "10";
    load_instance(fifo, options);
    FAIL() << "the FIFO was loaded";
  } catch (const InputError& loaded) {
    EXPECT_TRUE(mentions(loaded, "is a FIFO")) << loaded.what();
  }
}

TEST(HostileInstanceFile, DevicesAndDirectoriesAreRefused) {
  EXPECT_TRUE(mentions(read_error("/dev/zero"), "is a character device")) << read_error("/dev/zero").what();
  EXPECT_TRUE(mentions(read_error("/dev/null"), "not a regular file"));
  const TemporaryFolder folder("directory");
  EXPECT_TRUE(mentions(read_error(folder.path().string()), "is a directory"));
}

TEST(HostileInstanceFile, FileAboveTheSizeCapIsRefusedBeforeReading) {
  const TemporaryFolder folder("large");
  const std::string path = (folder.path() / "large.tsp").string();
  // A sparse file: it takes no disk space, but reading it would take 257 MiB of memory.
  std::FILE* file = std::fopen(path.c_str(), "wb");
  ASSERT_NE(file, nullptr);
  std::fclose(file);
  std::filesystem::resize_file(path, kMaxInputFileBytes + 1);
  const InputError error = read_error(path);
  EXPECT_TRUE(mentions(error, "above the 256 MiB limit")) << error.what();
}

TEST(HostileInstanceFile, CarriageReturnLineEndsReadLikeLineFeeds) {
  const std::string lf = read_fixture("tsplib/euc_tiny.tsp");
  const TemporaryFolder folder("line-ends");
  std::string cr = lf;
  std::string crlf;
  for (char& c : cr) c = c == '\n' ? '\r' : c;
  for (const char c : lf) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  const ReadInstance reference = read_instance_file(fixture("tsplib/euc_tiny.tsp"), {});
  for (const auto& [name, content] : {std::pair{"cr.tsp", cr}, std::pair{"crlf.tsp", crlf}}) {
    const ReadInstance read = read_instance_file(folder.write(name, content), {});
    ASSERT_EQ(read.instance.num_nodes(), reference.instance.num_nodes()) << name;
    EXPECT_EQ(read.instance.dense_distances(), reference.instance.dense_distances()) << name;
  }
  // Errors name the right line in a CR-only file: line 5 of the Chao fixture has a NaN.
  const std::string chao = read_fixture("malformed/chao_nan.txt");
  std::string chao_cr = chao;
  for (char& c : chao_cr) c = c == '\n' ? '\r' : c;
  const InputError error = read_error(folder.write("chao_cr.txt", chao_cr).string());
  EXPECT_EQ(error.line(), 5) << error.what();
}

TEST(HostileInstanceFile, CoordinatesWhoseDistancesOverflowNameFileAndLine) {
  const std::string tsp = fixture("malformed/huge_coordinate.tsp").string();
  InputError error = read_error(tsp);
  EXPECT_EQ(error.file(), tsp);
  EXPECT_EQ(error.line(), 7) << error.what();
  EXPECT_TRUE(mentions(error, "too large")) << error.what();
  const std::string chao = fixture("malformed/chao_huge_coordinate.txt").string();
  error = read_error(chao);
  EXPECT_EQ(error.file(), chao);
  EXPECT_EQ(error.line(), 5) << error.what();
}

TEST(HostileInstanceFile, ScoresWhoseTotalOverflowsAreRefusedNamingTheFile) {
  const std::string chao = fixture("malformed/chao_score_total_overflow.txt").string();
  const InputError error = read_error(chao);
  EXPECT_EQ(error.file(), chao);
  EXPECT_TRUE(mentions(error, "2^53")) << error.what();
}

// Issue 14: coordinate files keep no n x n matrix, so 20 000 nodes load (they were refused at 16 384).
TEST(HostileInstanceFile, TwentyThousandCoordinateNodesLoadWithoutAMatrix) {
  const TemporaryFolder folder("nodes");
  std::string tsp = "NAME: big\nTYPE: TSP\nDIMENSION: 20000\nEDGE_WEIGHT_TYPE: EUC_2D\nNODE_COORD_SECTION\n";
  std::string chao = "n 20000\nm 2\ntmax 100\n";
  for (int k = 1; k <= 20000; ++k) {
    tsp += std::to_string(k) + " " + std::to_string(k % 1000) + " " + std::to_string(k / 1000) + "\n";
    chao += std::to_string(k % 1000) + " " + std::to_string(k / 1000) + " " + (k == 1 || k == 20000 ? "0" : "1") + "\n";
  }
  tsp += "EOF\n";
  const Instance big = read_instance_file(folder.write("big.tsp", tsp), {}).instance;
  EXPECT_EQ(big.num_targets(), 19999);
  EXPECT_FALSE(big.explicit_distances());
  EXPECT_EQ(big.distance(1, big.last_target()), tsplib_distance(TsplibMetric::euc_2d, {2, 0}, {0, 20}, false));
  EXPECT_EQ(big.distance(0, big.end_depot()), 0.0);
  const Instance chao_big = read_instance_file(folder.write("big.txt", chao), {}).instance;
  EXPECT_EQ(chao_big.num_targets(), 19998);
}

// The limit is memory, estimated at the header, before anything is read or allocated.
TEST(HostileInstanceFile, InstancesBeyondTheMemoryLimitAreRefusedAtTheirHeader) {
  const TemporaryFolder folder("nodes");
  const std::string huge_tsp = "NAME: big\nTYPE: TSP\nDIMENSION: 100000000\nEDGE_WEIGHT_TYPE: EUC_2D\n"
                               "NODE_COORD_SECTION\n1 0 0\n";
  InputError error = read_error(folder.write("huge.tsp", huge_tsp).string());
  EXPECT_EQ(error.line(), 3) << error.what();
  EXPECT_TRUE(mentions(error, "100000001 nodes need about 23.8 GiB to read, above the 4.0 GiB limit")) << error.what();
  // The largest DIMENSION an int64 holds (the fuzzer's find: counting the end depot overflowed).
  const std::string largest = "NAME: big\nDIMENSION: 9223372036854775807\nEDGE_WEIGHT_TYPE: EUC_2D\n";
  error = read_error(folder.write("largest.tsp", largest).string());
  EXPECT_EQ(error.line(), 2) << error.what();
  EXPECT_TRUE(mentions(error, "9223372036854775807 nodes need about")) << error.what();
  error = read_error(folder.write("huge.txt", "n 100000000\nm 2\ntmax 100\n0 0 0\n").string());
  EXPECT_EQ(error.line(), 1) << error.what();
  EXPECT_TRUE(mentions(error, "GiB")) << error.what();
  // An explicit matrix of 20 000 nodes is judged once both DIMENSION and EXPLICIT are known.
  const std::string explicit_matrix = "NAME: big\nTYPE: TSP\nDIMENSION: 20000\nEDGE_WEIGHT_TYPE: EXPLICIT\n"
                                      "EDGE_WEIGHT_FORMAT: FULL_MATRIX\nEDGE_WEIGHT_SECTION\n0 1\n";
  error = read_error(folder.write("explicit.tsp", explicit_matrix).string());
  EXPECT_EQ(error.line(), 4) << error.what();
  EXPECT_TRUE(mentions(error, "explicit 20001 x 20001 distance matrix need about 6.0 GiB")) << error.what();
  const std::string type_first = "NAME: big\nTYPE: TSP\nEDGE_WEIGHT_TYPE: EXPLICIT\nDIMENSION: 20000\n"
                                 "EDGE_WEIGHT_FORMAT: FULL_MATRIX\nEDGE_WEIGHT_SECTION\n0 1\n";
  error = read_error(folder.write("explicit2.tsp", type_first).string());
  EXPECT_EQ(error.line(), 4) << error.what();
  // 16 000 explicit nodes are within the limit: the file is read (and found truncated).
  const std::string within = "NAME: big\nTYPE: TSP\nDIMENSION: 16000\nEDGE_WEIGHT_TYPE: EXPLICIT\n"
                             "EDGE_WEIGHT_FORMAT: FULL_MATRIX\nEDGE_WEIGHT_SECTION\n0 1\n";
  error = read_error(folder.write("explicit3.tsp", within).string());
  EXPECT_TRUE(mentions(error, "truncated")) << error.what();
}

}  // namespace
}  // namespace uavcover
