// Experiment design files for the design reader's tests: one written in a fresh scratch folder,
// and the InputError message reading one gives.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "master/experiment.hpp"
#include "support/files.hpp"
#include "support/input_error.hpp"
#include "support/scratch_dir.hpp"

namespace snakebot::testing {

// `text` as design.toml in a fresh scratch folder named after `name`; its path.
inline std::string design_file(const std::string& name, const std::string& text) {
  const std::filesystem::path p = fresh_scratch_dir("experiment_" + name) / "design.toml";
  spit(p, text);
  return p.string();
}

// The message of the InputError that reading the design at `path` with the --set overrides
// `sets` throws, or "" if it reads.
inline std::string design_error(const std::string& path,
                                const std::vector<std::string>& sets = {}) {
  return input_error_of([&] { read_experiment_design(path, "/tmp/out", sets); });
}

}  // namespace snakebot::testing
