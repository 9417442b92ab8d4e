// The message of the InputError that `f` throws, or "" if it throws none: for tests of
// bad-input errors, which assert what the message names.
#pragma once

#include <functional>
#include <string>

#include "common/base/errors.hpp"

namespace snakebot::testing {

inline std::string input_error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace snakebot::testing
