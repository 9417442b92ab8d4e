#include "common/errors.hpp"

namespace snakebot {

std::string located(const std::string& source, long line, const std::string& what) {
  if (line > 0) return source + ":" + std::to_string(line) + ": " + what;
  return source + ": " + what;
}

}  // namespace snakebot
