// "Did you mean ...?" for misspelt names (config keys, command-line options).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace snakebot {

// Levenshtein distance (insertions, deletions, substitutions; case-sensitive) of a and b.
std::size_t edit_distance(std::string_view a, std::string_view b);

// The candidate nearest to `word`, if it is near enough to be a likely misspelling: one that
// differs only in case ("GP" for "gp"); else at most 2 edits (1 for words of 3-5 characters, none
// for shorter ones), ties to the first candidate; else the only candidate that `word` of 3 or
// more characters begins ("phys" for "physics").
std::optional<std::string> closest_name(std::string_view word,
                                        const std::vector<std::string>& candidates);

}  // namespace snakebot
