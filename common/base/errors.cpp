#include "common/base/errors.hpp"

#include <new>
#include <system_error>

namespace snakebot {

std::string located(const std::string& source, long line, const std::string& what) {
  if (line > 0) return source + ":" + std::to_string(line) + ": " + what;
  return source + ": " + what;
}

std::string excerpt(std::string_view text, std::size_t max) {
  std::string out;
  for (const char c : text.substr(0, max))
    out += (c >= 0x20 && c < 0x7f) ? c : '?';
  if (text.size() > max) out += "... (" + std::to_string(text.size()) + " characters)";
  return out;
}

namespace {

ErrorExit internal(const std::string& what) {
  return {ExitCode::Internal,
          "snakebot: internal error: " + what +
              "\nsnakebot: this is a bug in snakebot; please report it with the command line and "
              "this message"};
}

}  // namespace

ErrorExit error_exit(const std::exception_ptr& error) {
  try {
    std::rethrow_exception(error);
  } catch (const InputError& e) {
    return {ExitCode::BadInput, std::string("snakebot: error: ") + e.what()};
  } catch (const RuntimeFailure& e) {
    return {ExitCode::Failure, std::string("snakebot: failure: ") + e.what()};
  } catch (const std::system_error& e) {
    // A file system or an OS call that failed (std::filesystem's throwing calls among them).
    return {ExitCode::Failure, std::string("snakebot: failure: ") + e.what()};
  } catch (const std::bad_alloc& e) {
    return {ExitCode::Failure, std::string("snakebot: failure: ") + e.what()};
  } catch (const std::exception& e) {
    return internal(e.what());
  } catch (...) {
    return internal("an exception that is not a std::exception");
  }
}

}  // namespace snakebot
