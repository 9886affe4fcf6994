#pragma once
// A whole file as bytes, for tests that compare what a command or a writer produced.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace uavcover::testing {

inline std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace uavcover::testing
