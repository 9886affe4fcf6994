#pragma once
// Runs the real uavcover binary and captures its exit status, stdout and stderr.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "tests/temp_folder.h"
#include "tests/text_file.h"

namespace uavcover::testing {

struct CliResult {
  int status = -1;
  std::string out;
  std::string err;
};

// A path as one shell word for run_cli (the test folders hold no single quotes).
inline std::string quoted(const std::string& path) { return "'" + path + "'"; }
inline std::string quoted(const std::filesystem::path& path) { return quoted(path.string()); }

// `arguments` is a shell fragment (quote paths yourself). Runs with the repository as working folder.
inline CliResult run_cli(const std::string& arguments, const TempFolder& scratch) {
  const std::string out = scratch / ".stdout";
  const std::string err = scratch / ".stderr";
  const std::string command = std::string("cd '") + UAVCOVER_SOURCE_DIR + "' && '" + UAVCOVER_BINARY + "' " +
                              arguments + " > '" + out + "' 2> '" + err + "' < /dev/null";
  const int raw = std::system(command.c_str());
  CliResult result;
  result.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  result.out = read_text(out);
  result.err = read_text(err);
  return result;
}

// Number of lines in `text` (a final line without newline counts).
inline int line_count(const std::string& text) {
  int lines = 0;
  for (char c : text) lines += c == '\n';
  return lines + (!text.empty() && text.back() != '\n');
}

}  // namespace uavcover::testing
