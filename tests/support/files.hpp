// Reading and writing whole text files in tests (fixtures, outputs to compare).
#pragma once

#include <filesystem>
#include <fstream>
#include <string>

#include "common/base/errors.hpp"
#include "common/base/text_file.hpp"

namespace snakebot::testing {

// The file's whole content ("" if it cannot be read: the test then fails on what it expected).
inline std::string slurp(const std::filesystem::path& p) {
  try {
    return read_text_file(p.string());
  } catch (const InputError&) {
    return "";
  }
}

// Writes `text` to `p`, creating its folder.
inline void spit(const std::filesystem::path& p, const std::string& text) {
  std::filesystem::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

}  // namespace snakebot::testing
