#include "common/base/suggest.hpp"

#include <algorithm>
#include <cctype>
#include <numeric>

namespace snakebot {

std::size_t edit_distance(std::string_view a, std::string_view b) {
  // One row of the dynamic-programming table at a time.
  std::vector<std::size_t> row(b.size() + 1);
  std::iota(row.begin(), row.end(), std::size_t{0});
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::optional<std::string> closest_name(std::string_view word,
                                        const std::vector<std::string>& candidates) {
  const auto lower = [](std::string_view s) {
    std::string out(s);
    for (char& c : out)
      c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return out;
  };
  for (const std::string& c : candidates)
    if (lower(c) == lower(word)) return c;
  const std::size_t limit = word.size() < 3 ? 0 : word.size() < 6 ? 1 : 2;
  std::optional<std::string> best;
  std::size_t best_distance = limit + 1;
  for (const std::string& c : candidates) {
    const std::size_t d = edit_distance(word, c);
    if (d < best_distance) {
      best_distance = d;
      best = c;
    }
  }
  if (best || word.size() < 3) return best;
  // An abbreviation, if only one candidate has it as its beginning.
  std::optional<std::string> extended;
  for (const std::string& c : candidates) {
    if (c.size() <= word.size() || c.compare(0, word.size(), word) != 0) continue;
    if (extended) return std::nullopt;
    extended = c;
  }
  return extended;
}

}  // namespace snakebot
