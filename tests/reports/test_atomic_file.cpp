#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "reports/atomic_file.h"
#include "tests/temp_folder.h"

namespace uavcover {
namespace {

std::string content_of(const std::filesystem::path& path) {
  std::ifstream stream(path, std::ios::binary);
  std::ostringstream text;
  text << stream.rdbuf();
  return text.str();
}

std::vector<std::string> names_in(const std::filesystem::path& folder) {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    names.push_back(entry.path().filename().string());
  }
  return names;
}

TEST(AtomicFile, WritesTheContentAndLeavesNoTemporaryFile) {
  const testing::TempFolder folder;
  const auto path = folder.path() / "out.csv";
  const std::string content = std::string("a,b\n1,2\n") + std::string(100000, 'x') + '\0' + "tail";
  write_file_atomically(path, content);
  EXPECT_EQ(content_of(path), content);
  EXPECT_EQ(names_in(folder.path()), std::vector<std::string>{"out.csv"});
}

TEST(AtomicFile, ReplacesAnExistingFile) {
  const testing::TempFolder folder;
  const auto path = folder.path() / "out.json";
  write_file_atomically(path, "first version, longer than the second");
  write_file_atomically(path, "second");
  EXPECT_EQ(content_of(path), "second");
  EXPECT_EQ(names_in(folder.path()), std::vector<std::string>{"out.json"});
}

TEST(AtomicFile, ErrorsNameThePathAndLeaveNothing) {
  const testing::TempFolder folder;
  const auto path = folder.path() / "missing-folder" / "out.svg";
  try {
    write_file_atomically(path, "text");
    FAIL() << "wrote into a folder that does not exist";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find(path.string()), std::string::npos) << error.what();
  }
  EXPECT_TRUE(names_in(folder.path()).empty());
}

TEST(AtomicFile, ANameTakenByAFolderIsAnErrorAndLeavesNoTemporaryFile) {
  const testing::TempFolder folder;
  const auto path = folder.path() / "taken";
  std::filesystem::create_directories(path / "inside");
  EXPECT_THROW(write_file_atomically(path, "text"), std::runtime_error);
  EXPECT_EQ(names_in(folder.path()), std::vector<std::string>{"taken"});
}

}  // namespace
}  // namespace uavcover
