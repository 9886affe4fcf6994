// Output files under faults and mistakes: writers killed mid-way, device and FIFO targets, outputs
// that name an input or each other, two runs into one folder, unwritable folders.
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "reports/atomic_file.h"
#include "reports/output_paths.h"
#include "tests/temp_folder.h"
#include "tests/text_file.h"

namespace uavcover {
namespace {

namespace fs = std::filesystem;
using testing::TempFolder;

using testing::read_text;

int temporaries_of(const fs::path& target) {
  int count = 0;
  const std::string start = target.filename().string() + ".tmp-";
  for (const auto& entry : fs::directory_iterator(target.parent_path())) {
    count += entry.path().filename().string().rfind(start, 0) == 0 ? 1 : 0;
  }
  return count;
}

// A process id that was just in use and is not any more.
pid_t finished_process_id() {
  const pid_t child = fork();
  if (child == 0) _exit(0);
  int status = 0;
  waitpid(child, &status, 0);
  return child;
}

// Writing `target` must throw an error naming it and saying `cause`.
void expect_write_error(const fs::path& target, const std::string& cause) {
  try {
    write_file_atomically(target, "content");
    ADD_FAILURE() << "writing " << target << " succeeded";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(target.string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(cause), std::string::npos) << e.what();
  }
}

bool is_character_device(const fs::path& path) {
  struct stat status {};
  return stat(path.c_str(), &status) == 0 && S_ISCHR(status.st_mode);
}

TEST(AtomicFile, TheTemporaryOfAKilledWriterIsRemovedByTheNextWrite) {
  TempFolder dir;
  const fs::path target = dir.path() / "a.json";
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    TemporaryFile file(target);
    file.write("{\"half\":");
    raise(SIGKILL);  // the writer dies between write and commit: its temporary stays behind
    _exit(1);
  }
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));
  ASSERT_EQ(temporaries_of(target), 1);

  write_file_atomically(target, "{}");
  EXPECT_EQ(temporaries_of(target), 0);
  EXPECT_EQ(read_text(target), "{}");
}

TEST(AtomicFile, TemporariesOfLiveProcessesAndOtherHostsStay) {
  TempFolder dir;
  const fs::path target = dir.path() / "a.json";
  const std::string ours = temporary_prefix(target);  // "<target>.tmp-<pid>-<host>-"
  const std::string host = ours.substr(ours.size() - 9, 8);
  const std::string other_host = host == "00000000" ? "11111111" : "00000000";
  const std::string dead = std::to_string(finished_process_id());
  const std::vector<std::string> staying = {
      ours + "0badf00d",                                          // this process
      target.string() + ".tmp-1-" + host + "-0badf00d",           // a live process (init)
      target.string() + ".tmp-" + dead + "-" + other_host + "-0badf00d",  // another host
      target.string() + ".tmp-0badf00d",                          // no owner in the name
  };
  const std::string stale = target.string() + ".tmp-" + dead + "-" + host + "-0badf00d";
  for (const auto& name : staying) std::ofstream(name) << "x";
  std::ofstream(stale) << "x";

  EXPECT_EQ(remove_stale_temporaries(target), 1);
  EXPECT_FALSE(fs::exists(stale));
  for (const auto& name : staying) EXPECT_TRUE(fs::exists(name)) << name;
  // Another target's temporaries are never touched.
  const std::string other_target = (dir.path() / "b.json").string() + ".tmp-" + dead + "-" + host + "-0badf00d";
  std::ofstream(other_target) << "x";
  write_file_atomically(target, "{}");
  EXPECT_TRUE(fs::exists(other_target));
}

TEST(AtomicFile, AFifoIsWrittenInPlaceNotReplaced) {
  TempFolder dir;
  const fs::path fifo = dir.path() / "pipe";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  const int reader = open(fifo.c_str(), O_RDONLY | O_NONBLOCK);
  ASSERT_GE(reader, 0);
  write_file_atomically(fifo, "through the pipe");
  char buffer[64] = {};
  const ssize_t got = read(reader, buffer, sizeof buffer - 1);
  close(reader);
  EXPECT_EQ(std::string(buffer, got > 0 ? static_cast<std::size_t>(got) : 0U), "through the pipe");
  struct stat status {};
  ASSERT_EQ(stat(fifo.c_str(), &status), 0);
  EXPECT_TRUE(S_ISFIFO(status.st_mode));
  EXPECT_EQ(temporaries_of(fifo), 0);
}

TEST(AtomicFile, AFifoNobodyReadsIsAClearErrorNotAHang) {
  TempFolder dir;
  const fs::path fifo = dir.path() / "pipe";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  expect_write_error(fifo, "no process reads");
  struct stat status {};
  ASSERT_EQ(stat(fifo.c_str(), &status), 0);
  EXPECT_TRUE(S_ISFIFO(status.st_mode));
}

// Device nodes of our own (the null and the full device), so that a regression cannot replace the
// machine's /dev/null. Needs root (CI runs as root) and a folder that allows devices.
fs::path make_device(const fs::path& path, unsigned minor) {
  if (geteuid() != 0) return {};
  if (mknod(path.c_str(), S_IFCHR | 0666, makedev(1, minor)) != 0) return {};
  const int probe = open(path.c_str(), O_WRONLY);
  if (probe < 0) return {};  // a nodev mount
  close(probe);
  return path;
}

TEST(AtomicFile, TheNullDeviceStaysADevice) {
  TempFolder dir;
  const fs::path null_device = make_device(dir.path() / "null", 3);
  if (null_device.empty()) GTEST_SKIP() << "needs root and a folder that allows device nodes";
  write_file_atomically(null_device, "discarded");
  EXPECT_TRUE(is_character_device(null_device));
  EXPECT_EQ(temporaries_of(null_device), 0);
}

TEST(AtomicFile, TheFullDeviceGivesAClearErrorAndStaysADevice) {
  TempFolder dir;
  const fs::path full_device = make_device(dir.path() / "full", 7);
  if (full_device.empty()) GTEST_SKIP() << "needs root and a folder that allows device nodes";
  expect_write_error(full_device, "No space left on device");
  EXPECT_TRUE(is_character_device(full_device));
  EXPECT_EQ(temporaries_of(full_device), 0);
}

TEST(OutputPaths, AnOutputThatIsAnInputIsRefused) {
  TempFolder dir;
  const fs::path input = dir.path() / "in.tsp";
  std::ofstream(input) << "NAME: x\n";
  fs::create_directories(dir.path() / "sub");
  for (const fs::path& alias : {input, dir.path() / "sub" / ".." / "in.tsp", dir.path() / "." / "in.tsp"}) {
    try {
      check_output_paths({{"--json", alias}}, {{"instance", input}});
      FAIL() << alias << " was accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("--json"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("instance"), std::string::npos) << e.what();
    }
  }
  fs::create_symlink(input, dir.path() / "link.json");
  EXPECT_THROW(check_output_paths({{"--svg", dir.path() / "link.json"}}, {{"instance", input}}), std::invalid_argument);
  EXPECT_NO_THROW(check_output_paths({{"--json", dir.path() / "out.json"}}, {{"instance", input}}));
}

TEST(OutputPaths, TwoOutputsIntoOneFileAreRefusedExistingOrNot) {
  TempFolder dir;
  const fs::path a = dir.path() / "a.json";
  const fs::path same_a = dir.path() / "." / "a.json";
  EXPECT_THROW(check_output_paths({{"--json", a}, {"--svg", same_a}}, {}), std::invalid_argument);
  std::ofstream(a) << "{}";
  EXPECT_THROW(check_output_paths({{"--json", a}, {"--trace", same_a}}, {}), std::invalid_argument);
  EXPECT_NO_THROW(check_output_paths({{"--json", a}, {"--svg", dir.path() / "a.svg"}, {"--trace", ""}}, {}));
  // A device may take several outputs.
  EXPECT_NO_THROW(check_output_paths({{"--json", "/dev/null"}, {"--svg", "/dev/null"}}, {}));
}

TEST(OutputFolderLock, ASecondRunIntoTheSameFolderFailsAtOnceNamingTheHolder) {
  TempFolder dir;
  std::optional<OutputFolderLock> first(std::in_place, dir.path());
  try {
    OutputFolderLock second(dir.path());
    FAIL() << "two locks on one folder";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("in use by another uavcover run"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(std::to_string(getpid())), std::string::npos) << e.what();
  }
  first.reset();
  EXPECT_NO_THROW(OutputFolderLock third(dir.path()));
}

TEST(OutputFolderLock, AnotherProcessHoldingTheLockIsSeen) {
  TempFolder dir;
  int ready[2];
  ASSERT_EQ(pipe(ready), 0);
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    OutputFolderLock lock(dir.path());
    const char byte = 'x';
    if (write(ready[1], &byte, 1) != 1) _exit(1);
    pause();  // until killed
    _exit(0);
  }
  char byte = 0;
  ASSERT_EQ(read(ready[0], &byte, 1), 1);
  EXPECT_THROW(OutputFolderLock(dir.path()), std::invalid_argument);
  kill(child, SIGKILL);
  int status = 0;
  waitpid(child, &status, 0);
  close(ready[0]);
  close(ready[1]);
  EXPECT_NO_THROW(OutputFolderLock(dir.path()));  // the lock ends with its process
}

TEST(PrepareOutputFolder, AnUnwritableOrImpossibleFolderFailsWithOneLine) {
  TempFolder dir;
  for (const fs::path& bad : {fs::path("/proc/uavcover-no-such-folder"), dir.path() / "file" / "sub"}) {
    std::ofstream(dir.path() / "file") << "x";
    try {
      prepare_output_folder(bad);
      FAIL() << bad << " was accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(bad.string()), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(probe_writable_folder("/proc", "/proc/x.csv"), std::invalid_argument);
  EXPECT_NO_THROW(prepare_output_folder(dir.path() / "new" / "deep"));
  EXPECT_TRUE(fs::is_directory(dir.path() / "new" / "deep"));
  EXPECT_TRUE(fs::is_empty(dir.path() / "new" / "deep"));  // the probe is gone
}

}  // namespace
}  // namespace uavcover
