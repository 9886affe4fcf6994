// OutputBatch's commit: a termination signal that arrives between two renames waits until the last
// one, so the files of one command are never left half old, half new by SIGTERM or SIGINT.
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <cerrno>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "experiments/output_batch.h"
#include "tests/text_file.h"

namespace uavcover {
namespace {

namespace fs = std::filesystem;

using testing::read_text;

TEST(OutputBatch, SigtermBetweenTwoRenamesWaitsUntilTheLastOne) {
  const fs::path dir = fs::temp_directory_path() / ("uavcover-batch-sigterm-" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path first = dir / "a.json", pipe = dir / "pipe", last = dir / "b.svg";
  std::ofstream(first) << "old a";
  std::ofstream(last) << "old b";
  ASSERT_EQ(mkfifo(pipe.c_str(), 0600), 0);
  const int reader = open(pipe.c_str(), O_RDONLY | O_NONBLOCK);
  ASSERT_GE(reader, 0);

  // The FIFO between the two files holds the commit: its content is larger than the pipe buffer,
  // so the writer blocks there, after the first rename and before the last, until we drain it.
  const std::string big(1 << 20, 'x');
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    close(reader);
    OutputBatch batch;
    batch.add(first.string(), "new a");
    batch.add(pipe.string(), big);
    batch.add(last.string(), "new b");
    batch.write_all();
    _exit(0);
  }
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (read_text(first) != "new a" && std::chrono::steady_clock::now() < give_up) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ASSERT_EQ(read_text(first), "new a");
  std::this_thread::sleep_for(std::chrono::milliseconds(100));  // the writer is blocked on the FIFO
  EXPECT_EQ(read_text(last), "old b");
  kill(child, SIGTERM);

  std::size_t drained = 0;
  char buffer[65536];
  while (std::chrono::steady_clock::now() < give_up) {
    const ssize_t got = read(reader, buffer, sizeof buffer);
    if (got > 0) {
      drained += static_cast<std::size_t>(got);
    } else if (got == 0 && drained > 0) {
      break;  // the writer closed the FIFO
    } else {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  }
  close(reader);
  int status = 0;
  waitpid(child, &status, 0);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM) << "status " << status;
  EXPECT_EQ(drained, big.size());
  EXPECT_EQ(read_text(last), "new b");  // the signal waited for the last rename
  fs::remove_all(dir);
}

}  // namespace
}  // namespace uavcover
