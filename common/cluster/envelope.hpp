// The envelope of every master/worker message: the MPI tag says what it is, the first line of
// the bytes carries the job id (and, in a reply, the worker process's CPU time and peak memory so
// far), the rest is the payload (common/cluster/protocol.hpp gives its forms).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "common/base/process_usage.hpp"

namespace snakebot {

enum class MessageTag : int {
  Job = 1,    // master -> worker: a job to run
  Reply = 2,  // worker -> master: the job's reply
  Stop = 3,   // master -> worker: no more jobs, exit cleanly
  // master -> worker on a stop request: do not start the jobs received and not started yet
  Cancel = 4,
  Skipped = 5,  // worker -> master: a job that was cancelled before it started (no payload)
};

struct Envelope {
  std::uint64_t id = 0;
  std::string payload;
  std::optional<ProcessUsage> sender_usage;  // a reply's: its worker's use so far
};

// "id\npayload".
std::string seal(std::uint64_t id, std::string_view payload);
// A reply: "id usage=CPU_S,PEAK_RSS_MIB\npayload", both numbers read back bit-identical.
std::string seal(std::uint64_t id, std::string_view payload, const ProcessUsage& usage);
// Parses sealed bytes; a malformed envelope is an InputError naming `source` (e.g. "message from
// rank 3").
Envelope open(const std::vector<char>& bytes, const std::string& source);

}  // namespace snakebot
