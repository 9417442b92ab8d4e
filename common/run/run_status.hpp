// The status of a run as summary.json records it (and, Running or Finished, as its checkpoint
// does): the one enum for both files and for `snakebot status`.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

namespace snakebot {

enum class RunStatus : std::uint8_t {
  Running,   // a generation is recorded and more are to come
  Stopped,   // stopped by a signal at a safe point: resume it (its checkpoint is valid)
  Finished,  // ended at a generation cap or at the target fitness
};

// "running", "stopped", "finished": the names in summary.json, checkpoints and `snakebot status`.
std::string_view name(RunStatus s);
// The status named `n`, nothing for any other text.
std::optional<RunStatus> run_status_from_name(std::string_view n);

}  // namespace snakebot
