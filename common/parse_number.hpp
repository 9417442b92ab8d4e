// Strict number parsing for our text formats (messages, checkpoints): the whole text must be the
// number, nothing before or after it, in std::from_chars's syntax.
#pragma once

#include <charconv>
#include <optional>
#include <string_view>

namespace snakebot {

// The number `text` spells, or nothing if it is empty, malformed, out of range or followed by
// anything.
template <class T>
std::optional<T> parse_number(std::string_view text) {
  T v{};
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return v;
}

}  // namespace snakebot
