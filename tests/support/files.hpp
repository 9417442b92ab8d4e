// Reading and writing whole text files in tests (fixtures, outputs to compare).
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace snakebot::testing {

// The file's whole content ("" if it cannot be read).
inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Writes `text` to `p`, creating its folder.
inline void spit(const std::filesystem::path& p, const std::string& text) {
  std::filesystem::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

}  // namespace snakebot::testing
