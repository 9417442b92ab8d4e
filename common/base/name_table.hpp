// Enum <-> name tables: the names used in configs, command lines, JSON and messages. Every enum
// with names has one table, in the order messages list them; name(), *_from_name() and the config
// readers (TableReader::choice) all go through it.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string_view>
#include <utility>

namespace snakebot {

// The names of the N values of enum E, each once.
template <class E, std::size_t N>
using NameTable = std::array<std::pair<std::string_view, E>, N>;

// The name of `e` in `table`, "?" if it has none.
template <class E, std::size_t N>
std::string_view name_of(const std::array<std::pair<std::string_view, E>, N>& table, E e) {
  for (const auto& [n, v] : table)
    if (v == e) return n;
  return "?";
}

// The value named `n` in `table`, if any.
template <class E, std::size_t N>
std::optional<E> from_name(const std::array<std::pair<std::string_view, E>, N>& table,
                           std::string_view n) {
  for (const auto& [s, v] : table)
    if (s == n) return v;
  return std::nullopt;
}

}  // namespace snakebot
