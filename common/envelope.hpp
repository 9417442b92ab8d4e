// The envelope of every master/worker message: the MPI tag says what it is, the first line of
// the bytes carries the job id, the rest is the payload (common/protocol.hpp gives its forms).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace snakebot {

enum class MessageTag : int {
  Job = 1,    // master -> worker: a job to run
  Reply = 2,  // worker -> master: the job's reply
  Stop = 3,   // master -> worker: no more jobs, exit cleanly
};

struct Envelope {
  std::uint64_t id = 0;
  std::string payload;
};

// "id\npayload".
std::string seal(std::uint64_t id, std::string_view payload);
// Parses sealed bytes; a malformed envelope is an InputError naming `source` (e.g. "message from
// rank 3").
Envelope open(const std::vector<char>& bytes, const std::string& source);

}  // namespace snakebot
