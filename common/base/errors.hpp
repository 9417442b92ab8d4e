// Typed errors of snakebot. Each is caught once, at the top of the program, and turned into a
// clear message and an exit code. None ever crosses an MPI call.
#pragma once

#include <cstddef>
#include <exception>
#include <stdexcept>
#include <string>
#include <string_view>

namespace snakebot {

// The base of snakebot's typed errors: what went wrong, in a sentence fit for the user.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Bad user input: a config, genome, checkpoint or message that is malformed or out of range.
// The message names what and where (file, line, key). Exit code 2.
class InputError : public Error {
 public:
  using Error::Error;
};

// A failure of the environment: a file that cannot be written, a worker rank that died.
// Exit code 1.
class RuntimeFailure : public Error {
 public:
  using Error::Error;
};

// A broken invariant: a function called against its contract, a state that cannot be. A bug in
// snakebot, never the user's doing; the message asks to report it. Exit code 3.
class InternalError : public Error {
 public:
  using Error::Error;
};

// Exit codes of the snakebot executable (3 is used by no script: the Slurm scripts requeue on 0
// and fail the task on any other code).
enum class ExitCode : int { Ok = 0, Failure = 1, BadInput = 2, Internal = 3 };

// How the program ends for an exception that reached its top: the exit code and the message for
// stderr (one or more lines, each "snakebot: ...", no newline at the end). InputError gives
// BadInput, RuntimeFailure and failures of the system (std::system_error, std::bad_alloc) give
// Failure, InternalError and anything else (another exception is a bug too) give Internal with a
// request to report it.
struct ErrorExit {
  ExitCode code;
  std::string message;
};
ErrorExit error_exit(const std::exception_ptr& error);

// "file:line: what" — the form of every located input error.
std::string located(const std::string& source, long line, const std::string& what);

// User text (a value, a key, a line) as an error message quotes it: printable characters only
// ('?' for the others) and at most `max` of them, a longer text cut with "..." and its length
// ("abc... (20000000 characters)"), so that a huge value never makes a huge message.
std::string excerpt(std::string_view text, std::size_t max = 60);

}  // namespace snakebot
