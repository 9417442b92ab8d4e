// Numbers in our text formats (messages, checkpoints, genomes, configs): strict parsing (the whole
// text must be the number, in std::from_chars's syntax) and the shortest exact printing.
#pragma once

#include <array>
#include <charconv>
#include <optional>
#include <string>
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

// The shortest decimal that reads back bit-identical (std::to_chars), e.g. "0.1", "1e-300".
inline std::string format_double(double value) {
  std::array<char, 32> buf{};
  const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), value);
  return std::string(buf.data(), r.ptr);
}

}  // namespace snakebot
